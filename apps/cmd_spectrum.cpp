// `whip spectrum`: the spectral analysis of section 5.2.2 (figure 5-2). The
// fixed-pivot chain is excited by eq. 4.1, its N-th relative joint angle
// recorded, and a segment of it windowed (Hann), zero-padded and transformed;
// the refined peak is compared with the lowest linear mode (eq. 5.1), and the
// raw 1/T-bin estimate shows the thesis's 1.175 Hz = 47 x 0.025 Hz.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "optimize/chain_record.hpp"
#include "optimize/spectrum_experiment.hpp"
#include "apps/commands.hpp"
#include "apps/damped_sine_json.hpp"
#include "apps/damping_runs.hpp"
#include "apps/integrator_options.hpp"
#include "apps/list_parse.hpp"
#include "apps/model_options.hpp"
#include "apps/plot_script.hpp"
#include "apps/number_option.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

constexpr PlotKind kSpectrumPlot{"out/spectrum", "spectrum", "plot_spectrum.py"};

struct SpectrumCliOptions {
  ModelOptions model;
  IntegratorCliOptions integrator;
  SpectrumExperimentOptions experiment;
  std::string dampings;
  std::optional<std::string> plot;
  bool json = false;
};

struct Run {
  double damping = 0.0;
  SpectrumExperimentResult result;
};

// `reference`: the dominant peak's amplitude, for relative_amplitude.
nlohmann::json peak_json(const std::optional<SpectralPeak>& p, double reference) {
  if (!p) return nullptr;
  return {{"frequency_hz", p->frequency_hz},
          {"bin_frequency_hz", p->bin_frequency_hz},
          {"amplitude", p->magnitude},
          {"relative_amplitude", reference > 0.0 ? p->magnitude / reference : 0.0}};
}

nlohmann::json run_json(const Run& run) {
  const SpectrumExperimentResult& r = run.result;
  const SegmentAnalysis& a = r.analysis;
  nlohmann::json modes = nlohmann::json::array();
  const double reference = a.dominant ? a.dominant->magnitude : 0.0;
  for (const ModePeak& m : a.mode_peaks)
    modes.push_back(
        {{"theory_hz", m.theory_hz}, {"decay_time_s", finite_or_null(m.decay_time_s)}, {"peak", peak_json(m.peak, reference)}});
  nlohmann::json j = {{"damping", run.damping},
                      {"lowest_theory_hz", r.theory_hz.empty() ? nlohmann::json() : nlohmann::json(r.theory_hz[0])},
                      {"dominant_hz", a.dominant ? nlohmann::json(a.dominant->frequency_hz) : nlohmann::json()},
                      {"dominant_amplitude", a.dominant ? nlohmann::json(a.dominant->magnitude) : nlohmann::json()},
                      {"raw_bin_hz", a.raw ? nlohmann::json(a.raw->bin_frequency_hz) : nlohmann::json()},
                      {"raw_bin_index", a.raw ? nlohmann::json(a.raw->bin) : nlohmann::json()},
                      {"modes", modes},
                      {"steps", r.stats.steps},
                      {"evaluations", r.stats.evaluations},
                      {"wall_s", r.wall_s}};
  if (a.dominant && !r.theory_hz.empty()) j["dominant_minus_theory_hz"] = a.dominant->frequency_hz - r.theory_hz[0];
  if (a.fit) j["damped_sine_fit"] = damped_sine_fit_json(*a.fit);
  return j;
}

void print_run(const Run& run) {
  const SpectrumExperimentResult& r = run.result;
  const SegmentAnalysis& a = r.analysis;
  fmt::print("\nb = {:g} N m s/rad ({} steps, {:.2f} s)\n", run.damping, r.stats.steps, r.wall_s);
  if (a.dominant) {
    fmt::print("  dominant peak   {:.6f} Hz (refined), amplitude {:.4g} rad\n", a.dominant->frequency_hz,
               a.dominant->magnitude);
    if (!r.theory_hz.empty())
      fmt::print("  lowest mode     {:.6f} Hz (linear theory): difference {:+.2e} Hz\n", r.theory_hz[0],
                 a.dominant->frequency_hz - r.theory_hz[0]);
  }
  if (a.raw)
    fmt::print("  raw bin         {:.6f} Hz = {} x {:.6g} Hz (unpadded, rectangular)\n", a.raw->bin_frequency_hz,
               a.raw->bin, a.raw_spectrum.bin_hz());
  fmt::print("  {:>4}  {:>12}  {:>12}  {:>12}  {:>15}  {:>12}\n", "mode", "theory [Hz]", "decay [s]", "peak [Hz]",
             "amplitude [rad]", "/ dominant");
  for (std::size_t i = 0; i < a.mode_peaks.size(); ++i) {
    const ModePeak& m = a.mode_peaks[i];
    const std::string tau = std::isfinite(m.decay_time_s) ? fmt::format("{:.5g}", m.decay_time_s) : "undamped";
    const std::string f = m.peak ? fmt::format("{:.6f}", m.peak->frequency_hz) : "none";
    const std::string amp = m.peak ? fmt::format("{:.4g}", m.peak->magnitude) : "-";
    const std::string rel = m.peak && a.dominant ? fmt::format("{:.3g}", m.peak->magnitude / a.dominant->magnitude) : "-";
    fmt::print("  {:>4}  {:>12.6f}  {:>12}  {:>12}  {:>15}  {:>12}\n", i + 1, m.theory_hz, tau, f, amp, rel);
  }
  if (a.fit) {
    const DampedSine& c = a.fit->fit;
    const std::string tau = std::isfinite(c.decay_time()) ? fmt::format("{:.5g} s", c.decay_time()) : "undamped";
    fmt::print("  eq. 6.1 fit     f {:.6f} Hz, tau {}, C {:.4g} rad, phi {:.4f} rad (rms {:.3g}{})\n",
               c.frequency_hz, tau, c.amplitude, c.phase, a.fit->rms_residual,
               a.fit->converged ? "" : ", not converged: " + a.fit->message);
  }
}

// Figure 5-2: per run the record and the spectrum as CSV, the summary as JSON, then the script.
std::string plot_spectrum(const std::string& arg, const nlohmann::json& summary, const std::vector<Run>& runs) {
  const PlotTarget target = plot_target(arg, kSpectrumPlot);
  nlohmann::json data = summary;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SpectrumExperimentResult& r = runs[i].result;
    const std::string series = target.data(fmt::format("_run{}_series.csv", i + 1)).string();
    const std::string spectrum = target.data(fmt::format("_run{}_spectrum.csv", i + 1)).string();
    const std::string raw = target.data(fmt::format("_run{}_raw.csv", i + 1)).string();
    write_columns(series, {"t", "angle"}, {&r.time, &r.angle});
    // Up to a quarter above the highest mode (at least 2 Hz), not the whole Nyquist band.
    const double top = r.theory_hz.empty() ? 2.0 : std::max(2.0, 1.25 * r.theory_hz.back());
    for (const auto& [path, s] : {std::pair{spectrum, &r.analysis.spectrum}, std::pair{raw, &r.analysis.raw_spectrum}}) {
      const Eigen::Index bins = std::min<Eigen::Index>(s->magnitude.size(), static_cast<Eigen::Index>(top / s->bin_hz()) + 1);
      const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(bins, 0.0, static_cast<double>(bins - 1) * s->bin_hz());
      const Eigen::VectorXd m = s->magnitude.head(bins);
      write_columns(path, {"frequency_hz", "amplitude"}, {&f, &m});
    }
    data["runs"][i]["theory_hz"] = r.theory_hz;
    data["runs"][i]["files"] = {{"series", series}, {"spectrum", spectrum}, {"raw", raw}};
  }
  return draw_plot(target, kSpectrumPlot, data);
}

void run_spectrum(const SpectrumCliOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  require_fixed_pivot_chain(config, "whip spectrum");
  const IntegratorOptions io = resolve_integrator(o.integrator);
  const SpectrumExperimentOptions& e = o.experiment;
  e.validate();
  check_uniform_sampling(io, e.sample_rate);
  std::vector<Run> runs;
  for (const DampingRun& d : damping_runs(config, o.dampings, o.plot.has_value())) {
    try {
      runs.push_back({d.damping, run_spectrum_experiment(d.config, io, e)});
    } catch (const AnalysisError& err) {
      throw NumericalError(fmt::format("b = {:g}: {}", d.damping, err.what()));
    }
  }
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
  for (const Run& r : runs) j["runs"].push_back(run_json(r));

  if (o.json) {
    if (o.plot) j["plot"] = plot_spectrum(*o.plot, j, runs);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{}: q{} after eq. 4.1 (A, t0, w) = ({:g}, {:g}, {:g}), {} with h = {:g} s, {:g} s at {:g} Hz\n",
             config.description, config.whip.nodes(), e.amplitude, e.start, e.width, to_string(io.kind), io.dt,
             e.duration, e.sample_rate);
  fmt::print("segment {:g} s .. {:g} s: {} samples, Hann window, padded to {} (bin {:.3g} Hz; raw bin {:g} Hz)\n",
             e.segment_start, e.segment_end, e.segment_samples(), e.padded_length, e.sample_rate / e.padded_length,
             1.0 / segment_s);
  for (const Run& r : runs) print_run(r);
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
  const auto number = [&](const char* name, double& out, const char* help) {
    add_number_option(*sub, name, out, help)->group("Experiment");
  };
  number("--amplitude", e.amplitude, "Eq. 4.1 pivot displacement A [m] along x (default 0.02)");
  number("--start", e.start, "Eq. 4.1 start t0 [s] (default 1.5)");
  number("--width", e.width, "Eq. 4.1 duration w [s] (default 0.1)");
  number("--duration", e.duration, "Record length [s] (default 300)");
  number("--sample-rate", e.sample_rate, "Samples per second [Hz] (default 500)");
  number("--segment-start", e.segment_start, "Analysed segment's start [s] (default 20)");
  number("--segment-end", e.segment_end, "Analysed segment's end [s], excluded, inside the record (default 60)");
  sub->add_option_function<std::string>(
         "--pad-to", [&e](const std::string& v) { e.padded_length = parse_integer(v, "--pad-to"); },
         "FFT length after zero-padding, at least the segment's samples (default 1048576 = 2^20)")
      ->type_name("N")
      ->group("Experiment");
  sub->add_flag("--fit", e.fit_damped_sine, "Also fit eq. 6.1 (a damped sinusoid) to the segment by Nelder-Mead")
      ->group("Experiment");
  add_dampings_option(*sub, o->dampings);
  add_plot_option(*sub, o->plot, "figure 5-2 (record and spectrum per b)", kSpectrumPlot);
  sub->add_flag("--json", o->json,
                "Print one JSON object {segment, raw_bin_width_hz, ..., \"runs\": [{damping, dominant_hz, "
                "lowest_theory_hz, raw_bin_hz, modes, ...}]}");
  sub->footer("The whip is a planar chain on a fixed pivot (--arm none). Exit 3 when a run diverges.");
  sub->callback([o] { run_spectrum(*o); });
}

}  // namespace whip::cli
