// `whip spectrum`: the spectral analysis of section 5.2.2 (figure 5-2;
// apps/studies/spectrum_study.hpp). The fixed-pivot chain is excited by eq.
// 4.1, its N-th relative joint angle recorded, and a segment of it windowed
// (Hann), zero-padded and transformed; the refined peak is compared with the
// lowest linear mode (eq. 5.1), and the raw 1/T-bin estimate shows the
// thesis's 1.175 Hz = 47 x 0.025 Hz.
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/damping_runs.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/spectrum_report.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

struct SpectrumCliOptions {
  ModelOptions model;
  IntegratorCliOptions integrator;
  SpectrumExperimentOptions experiment;
  std::string dampings;
  std::optional<std::string> plot;
  bool json = false;
  bool quiet = false;
};

void run_spectrum(const SpectrumCliOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  studies::SpectrumStudyOptions s;
  s.integrator = resolve_integrator(o.integrator);
  s.experiment = o.experiment;
  s.runs = damping_runs(config, o.dampings, o.plot.has_value());
  const IntegratorOptions& io = s.integrator;
  const SpectrumExperimentOptions& e = s.experiment;
  // One study call per damping, for the progress line (the runs are independent).
  std::vector<studies::SpectrumRun> runs;
  ProgressLine progress("spectrum: run", static_cast<long>(s.runs.size()), !o.quiet);
  progress.update(0);
  for (const studies::DampingRun& d : s.runs) {
    studies::SpectrumStudyOptions one = s;
    one.runs = {d};
    runs.push_back(with_flags({{"step", "--dt"}, {"sample rate", "--sample-rate"}},
                              [&] { return studies::run_spectrum_study(one); })
                       .front());
    progress.update(static_cast<long>(runs.size()), fmt::format("b = {:g} done", d.damping));
  }
  progress.finish();
  const double segment_s = e.segment_samples() / e.sample_rate;
  nlohmann::json j = {{"description", config.description},
                      {"integrator", to_string(io.kind)},
                      {"dt", io.dt},
                      {"excitation", {{"amplitude", e.amplitude}, {"start", e.start}, {"width", e.width}}},
                      {"duration", e.duration},
                      {"sample_rate", e.sample_rate},
                      {"signal", fmt::format("q{} (relative angle of joint {})", config.whip.nodes(), config.whip.nodes())},
                      {"segment", {e.segment_start, e.segment_end}},
                      {"segment_samples", e.segment_samples()},
                      {"raw_bin_width_hz", 1.0 / segment_s},
                      {"padded_length", e.padded_length},
                      {"padded_bin_width_hz", e.sample_rate / e.padded_length},
                      {"window", "hann"}};
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) j["runs"].push_back(spectrum_run_json(r));

  if (o.json) {
    if (o.plot) j["plot"] = plot_spectrum(*o.plot, j, runs);
    print_json(j);
    return;
  }
  fmt::print("{}: q{} after eq. 4.1 (A, t0, w) = ({:g}, {:g}, {:g}), {} with h = {:g} s, {:g} s at {:g} Hz\n",
             config.description, config.whip.nodes(), e.amplitude, e.start, e.width, to_string(io.kind), io.dt,
             e.duration, e.sample_rate);
  fmt::print("segment {:g} s .. {:g} s: {} samples, Hann window, padded to {} (bin {:.3g} Hz; raw bin {:g} Hz)\n",
             e.segment_start, e.segment_end, e.segment_samples(), e.padded_length, e.sample_rate / e.padded_length,
             1.0 / segment_s);
  for (const auto& r : runs) print_spectrum_run(r);
  if (o.plot) fmt::print("plot: {}\n", plot_spectrum(*o.plot, j, runs));
}

}  // namespace

void register_spectrum(CLI::App& app) {
  auto o = std::make_shared<SpectrumCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "spectrum", "Spectral analysis of the pivot-excited chain against its linear modes (section 5.2.2, figure 5-2)");
  add_model_options(*sub, o->model);
  add_integrator_options(*sub, o->integrator);
  SpectrumExperimentOptions& e = o->experiment;
  const auto number = [&](const char* name, double& out, const std::string& help) {
    add_number_option(*sub, name, out, help)->group("Experiment");
  };
  number("--amplitude", e.amplitude, "Eq. 4.1 pivot displacement A [m] along x " + default_note(e.amplitude));
  number("--start", e.start, "Eq. 4.1 start t0 [s] " + default_note(e.start));
  number("--width", e.width, "Eq. 4.1 duration w [s] " + default_note(e.width));
  number("--duration", e.duration, "Record length [s] " + default_note(e.duration));
  number("--sample-rate", e.sample_rate, "Samples per second [Hz] " + default_note(e.sample_rate));
  number("--segment-start", e.segment_start, "Analysed segment's start [s] " + default_note(e.segment_start));
  number("--segment-end", e.segment_end, "Analysed segment's end [s], excluded, inside the record " + default_note(e.segment_end));
  sub->add_option_function<std::string>(
         "--pad-to", [&e](const std::string& v) { e.padded_length = parse_integer(v, "--pad-to"); },
         "FFT length after zero-padding, at least the segment's samples " + default_note(e.padded_length))
      ->type_name("N")
      ->group("Experiment");
  sub->add_flag("--fit", e.fit_damped_sine, "Also fit eq. 6.1 (a damped sinusoid) to the segment by Nelder-Mead")
      ->group("Experiment");
  add_dampings_option(*sub, o->dampings);
  add_plot_option(*sub, o->plot, "figure 5-2 (record and spectrum per b)", spectrum_plot_kind());
  add_json_flag(*sub, o->json, "{segment, raw_bin_width_hz, ..., runs: [{damping, dominant_hz, lowest_theory_hz, raw_bin_hz, modes, ...}]}");
  add_quiet_flag(*sub, o->quiet);
  sub->footer("The whip is a planar chain on a fixed pivot (--arm none). Exit 3 when a run diverges.");
  sub->callback([o] { run_spectrum(*o); });
}

}  // namespace whip::cli
