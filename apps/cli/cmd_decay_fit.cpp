// `whip decay-fit`: figure 6-5 (apps/studies/decay_study.hpp): the released
// fitted whip's tip x(t), eq. 6.1 fitted by Nelder-Mead, against the lowest mode.
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/plot_script.hpp"
#include "apps/studies/decay_study.hpp"
#include "core/error.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::cli {
namespace {

constexpr PlotKind kDecayPlot{"out/decay-fit", "decay_fit", "plot_decay_fit.py"};

struct DecayFitCliOptions {
  ModelOptions model;
  IntegratorCliOptions integrator;
  DecayExperimentOptions experiment;
  std::optional<double> angle, tip_offset;
  std::optional<std::string> plot;
  bool json = false;
  bool quiet = false;
};

ModelConfig decay_model(ModelOptions m) {  // the fitted whip unless the options describe another
  if (!m.preset && !m.model_file && !m.nodes && !m.length && !m.mass) m.preset = "fitted";
  return resolve_model(m);
}

// Figure 6-5: the record with the fit as CSV, the summary as JSON, then the script.
std::string plot_decay(const std::string& arg, const nlohmann::json& summary, const DecayExperimentResult& r) {
  const PlotTarget target = plot_target(arg, kDecayPlot);
  Eigen::VectorXd fit(r.time.size());
  for (Eigen::Index j = 0; j < r.time.size(); ++j) fit[j] = r.fit.fit(r.time[j]);
  const std::string series = target.data("_series.csv").string();
  write_columns(series, {"t", "tip_x", "fit"}, {&r.time, &r.tip_x, &fit});
  nlohmann::json data = summary;
  data["files"] = {{"series", series}};
  return draw_plot(target, kDecayPlot, data);
}

nlohmann::json decay_json(const std::string& description, const IntegratorOptions& io, const studies::DecayStudyResult& d) {
  const DecayExperimentResult& r = d.result;
  const DampedSine& c = r.fit.fit;
  nlohmann::json j = to_json(c);  // frequency_hz, decay_time_s, amplitude, phase
  j.update({{"description", description},
                      {"integrator", to_string(io.kind)},
                      {"dt", io.dt},
                      {"angle", d.angle},
                      {"tip_offset", d.tip_offset},
                      {"duration", d.duration},
                      {"sample_rate", d.sample_rate},
                      {"fft_peak_hz", r.fft_peak_hz},
                      {"linear", mode_json(r.linear_frequency_hz, r.linear_decay_time_s)},
                      {"frequency_minus_linear_hz", c.frequency_hz - r.linear_frequency_hz},
                      {"damped_sine_fit", to_json(r.fit)},
                      {"steps", r.stats.steps},
                      {"wall_s", r.wall_s}});
  if (std::isfinite(c.decay_time()) && std::isfinite(r.linear_decay_time_s))
    j["decay_time_relative_error"] = c.decay_time() / r.linear_decay_time_s - 1.0;
  return j;
}

void print_text(const std::string& description, const IntegratorOptions& io, const studies::DecayStudyResult& d) {
  const DecayExperimentResult& r = d.result;
  const DampedSine& c = r.fit.fit;
  fmt::print("{}: released at {:.6g} rad (tip {:.4g} m out), {} s at {} Hz, {} with h = {:g} s\n", description,
             d.angle, d.tip_offset, d.duration, d.sample_rate, to_string(io.kind), io.dt);
  fmt::print("eq. 6.1 fit of the tip's x(t) (Nelder-Mead from the FFT peak {:.6f} Hz, {} evaluations{}):\n",
             r.fft_peak_hz, r.fit.evaluations, r.fit.converged ? "" : ", NOT converged: " + r.fit.message);
  const bool both_decay = std::isfinite(c.decay_time()) && std::isfinite(r.linear_decay_time_s);
  const std::string tau_error =
      both_decay ? fmt::format(", {:+.3f} %", 100.0 * (c.decay_time() / r.linear_decay_time_s - 1.0)) : "";
  const auto seconds = [](double t) { return std::isfinite(t) ? fmt::format("{:.6g} s", t) : "undamped"; };
  fmt::print("  C    {:.6g} m\n  tau  {}   (linear prediction {}{})\n", c.amplitude, seconds(c.decay_time()),
             seconds(r.linear_decay_time_s), tau_error);
  fmt::print("  f    {:.6f} Hz (linear prediction {:.6f} Hz, {:+.2e} Hz)\n  phi  {:.6f} rad\n", c.frequency_hz,
             r.linear_frequency_hz, c.frequency_hz - r.linear_frequency_hz, c.phase);
  fmt::print("  rms residual {:.4g} m\n", r.fit.rms_residual);
}

void run_decay_fit(const DecayFitCliOptions& o) {
  studies::DecayStudyOptions s;
  s.model = decay_model(o.model);
  s.integrator = resolve_integrator(o.integrator);
  s.experiment = o.experiment;
  s.angle = o.angle;
  s.tip_offset = o.tip_offset;
  const FlagNames flags = {
      {"step", "--dt"}, {"sample rate", "--sample-rate"}, {"release angle and tip offset", "--angle and --tip-offset"}};
  const studies::DecayStudyResult d = with_flags(flags, [&] { return studies::run_decay_study(s); });
  const nlohmann::json j = decay_json(s.model.description, s.integrator, d);
  if (o.json) {
    nlohmann::json out = j;
    if (o.plot) out["plot"] = plot_decay(*o.plot, j, d.result);
    print_json(out);
  } else {
    print_text(s.model.description, s.integrator, d);
    if (o.plot) fmt::print("plot: {}\n", plot_decay(*o.plot, j, d.result));
  }
  if (!d.result.fit.converged) throw NumericalError("the eq. 6.1 fit did not converge: " + d.result.fit.message);
}

}  // namespace

void register_decay_fit(CLI::App& app) {
  auto o = std::make_shared<DecayFitCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "decay-fit", "Fit eq. 6.1 to the released fitted whip's tip x(t) against its lowest linear mode (figure 6-5)");
  add_model_options(*sub, o->model);
  add_integrator_options(*sub, o->integrator);
  const auto number = [&](const char* name, auto& out, const std::string& help) {
    add_number_option(*sub, name, out, help)->group("Experiment");
  };
  number("--tip-offset", o->tip_offset, "Release the straight whip with its tip this far out in x [m] " + default_note(studies::DecayStudyOptions::default_tip_offset));
  number("--angle", o->angle, "Release angle of the straight whip [rad] (instead of --tip-offset)");
  number("--duration", o->experiment.duration, "Record length [s] " + default_note(o->experiment.duration));
  number("--sample-rate", o->experiment.sample_rate, "Samples per second [Hz] " + default_note(o->experiment.sample_rate));
  sub->add_option_function<std::string>(
         "--pad-to", [o](const std::string& v) { o->experiment.padded_length = parse_integer(v, "--pad-to"); },
         "FFT length of the starting frequency's spectrum " + default_note(o->experiment.padded_length))
      ->type_name("N")
      ->group("Experiment");
  add_plot_option(*sub, o->plot, "figure 6-5 (tip x, fit, envelope)", kDecayPlot);
  add_json_flag(*sub, o->json, "{frequency_hz, decay_time_s, amplitude, phase, linear: {frequency_hz, decay_time_s}, damped_sine_fit, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->footer("Default model: --whip fitted (table 6.1). The whip is a planar chain on a fixed pivot (--arm none). "
              "Exit 3 when the run diverges or the fit does not converge.");
  sub->callback([o] { run_decay_fit(*o); });
}

}  // namespace whip::cli
