// `whip decay-fit`: figure 6-5. The fitted whip (table 6.1), released from
// the fixed pivot straight and rotated so its tip starts 0.2 m out, is
// recorded for 20 s at 500 Hz; eq. 6.1 is fitted to the tip's x(t) by
// Nelder-Mead from the FFT peak and compared with the lowest linear mode.
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "optimize/chain_record.hpp"
#include "optimize/decay_experiment.hpp"
#include "apps/commands.hpp"
#include "apps/damped_sine_json.hpp"
#include "apps/integrator_options.hpp"
#include "apps/list_parse.hpp"
#include "apps/model_options.hpp"
#include "apps/plot_script.hpp"
#include "apps/number_option.hpp"
#include "core/error.hpp"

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
};

// The fitted whip unless the options describe another.
ModelConfig decay_model(ModelOptions m) {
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

void run_decay_fit(const DecayFitCliOptions& o) {
  const ModelConfig config = decay_model(o.model);
  require_fixed_pivot_chain(config, "whip decay-fit");
  const IntegratorOptions io = resolve_integrator(o.integrator);
  if (o.angle && o.tip_offset) throw InputError("--angle and --tip-offset both given: expected one of them");
  const double length = std::accumulate(config.whip.length.begin(), config.whip.length.end(), 0.0);
  DecayExperimentOptions e = o.experiment;
  e.angle = o.angle ? *o.angle : release_angle_for_tip_offset(o.tip_offset.value_or(0.2), length);
  DecayExperimentResult r;
  try {
    r = run_decay_experiment(config, io, e);
  } catch (const AnalysisError& err) {
    throw NumericalError(err.what());
  }
  const DampedSine& c = r.fit.fit;
  nlohmann::json j = {{"description", config.description},
                      {"integrator", to_string(io.kind)},
                      {"dt", io.dt},
                      {"angle", e.angle},
                      {"tip_offset", length * std::sin(e.angle)},
                      {"duration", e.duration},
                      {"sample_rate", e.sample_rate},
                      {"fft_peak_hz", r.fft_peak_hz},
                      {"frequency_hz", c.frequency_hz},
                      {"decay_time_s", finite_or_null(c.decay_time())},
                      {"amplitude", c.amplitude},
                      {"phase", c.phase},
                      {"linear", {{"frequency_hz", r.linear_frequency_hz}, {"decay_time_s", finite_or_null(r.linear_decay_time_s)}}},
                      {"frequency_minus_linear_hz", c.frequency_hz - r.linear_frequency_hz},
                      {"damped_sine_fit", damped_sine_fit_json(r.fit)},
                      {"steps", r.stats.steps},
                      {"wall_s", r.wall_s}};
  if (std::isfinite(c.decay_time()) && std::isfinite(r.linear_decay_time_s))
    j["decay_time_relative_error"] = c.decay_time() / r.linear_decay_time_s - 1.0;
  if (o.json) {
    if (o.plot) j["plot"] = plot_decay(*o.plot, j, r);
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{}: released at {:.6g} rad (tip {:.4g} m out), {} s at {} Hz, {} with h = {:g} s\n",
               config.description, e.angle, length * std::sin(e.angle), e.duration, e.sample_rate, to_string(io.kind),
               io.dt);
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
    if (o.plot) fmt::print("plot: {}\n", plot_decay(*o.plot, j, r));
  }
  if (!r.fit.converged) throw NumericalError("the eq. 6.1 fit did not converge: " + r.fit.message);
}

}  // namespace

void register_decay_fit(CLI::App& app) {
  auto o = std::make_shared<DecayFitCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "decay-fit", "Fit eq. 6.1 to the released fitted whip's tip x(t) against its lowest linear mode (figure 6-5)");
  add_model_options(*sub, o->model);
  add_integrator_options(*sub, o->integrator);
  const auto number = [&](const char* name, auto& out, const char* help) {
    add_number_option(*sub, name, out, help)->group("Experiment");
  };
  number("--tip-offset", o->tip_offset, "Release the straight whip with its tip this far out in x [m] (default 0.2)");
  number("--angle", o->angle, "Release angle of the straight whip [rad] (instead of --tip-offset)");
  number("--duration", o->experiment.duration, "Record length [s] (default 20)");
  number("--sample-rate", o->experiment.sample_rate, "Samples per second [Hz] (default 500)");
  sub->add_option_function<std::string>(
         "--pad-to", [o](const std::string& v) { o->experiment.padded_length = parse_integer(v, "--pad-to"); },
         "FFT length of the starting frequency's spectrum (default 1048576 = 2^20)")
      ->type_name("N")
      ->group("Experiment");
  add_plot_option(*sub, o->plot, "figure 6-5 (tip x, fit, envelope)", kDecayPlot);
  sub->add_flag("--json", o->json,
                "Print one JSON object {frequency_hz, decay_time_s, amplitude, phase, linear: {frequency_hz, "
                "decay_time_s}, damped_sine_fit, ...}");
  sub->footer("Default model: --whip fitted (table 6.1). The whip is a planar chain on a fixed pivot (--arm none). "
              "Exit 3 when the run diverges or the fit does not converge.");
  sub->callback([o] { run_decay_fit(*o); });
}

}  // namespace whip::cli
