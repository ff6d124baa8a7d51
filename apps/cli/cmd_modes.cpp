// `whip modes`: the linear modes about the hanging rest state (ch. 5, appendix A): frequency, decay
// time, damping ratio and shape of each underdamped mode, and the real eigenvalues. --dampings
// repeats it for several b; --plot draws the pole map (figure 5-1) and the mode shapes.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/damping_runs.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/plot_script.hpp"
#include "core/error.hpp"
#include "dynamics/linearization.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::cli {
namespace {

constexpr PlotKind kModesPlot{"out/modes", "modes", "plot_modes.py"};

struct ModesOptions {
  ModelOptions model;
  std::string source = "auto";
  std::string dampings;
  std::optional<std::string> plot;
  bool json = false, quiet = false;
  bool shapes = false;
};

ModalAnalysis analyse(const ModelConfig& config, const std::string& source) {
  const Model model = config.build();
  try {
    const Linearization lin = source == "analytic" ? linearize_analytic(config.whip, -model.gravity.z())
                                                   : linearize_engine(model);
    return modal_analysis(lin);
  } catch (const LinearizationError& e) {
    throw NumericalError(e.what());
  }
}

nlohmann::json modes_json(const std::string& source, int dof, const ModalAnalysis& modal) {
  nlohmann::json modes = nlohmann::json::array();
  for (const Mode& m : modal.modes) modes.push_back(to_json(m));
  return {{"source", source},
          {"dof", dof},
          {"undamped", modal.undamped},
          {"modes", modes},
          {"real_eigenvalues", modal.real_eigenvalues}};
}

void print_modes(const std::string& source, int dof, const ModalAnalysis& modal, bool shapes) {
  fmt::print("{} linearisation about rest, {} DOF: {} underdamped modes, {} real eigenvalues\n", source, dof,
             modal.modes.size(), modal.real_eigenvalues.size());
  fmt::print("{:>4}  {:>14}  {:>14}  {:>13}  {:>26}\n", "mode", "frequency [Hz]", "decay time [s]", "damping ratio",
             "eigenvalue [1/s]");
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    const Mode& m = modal.modes[i];
    const std::string tau = std::isfinite(m.decay_time_s) ? fmt::format("{:.8g}", m.decay_time_s) : "undamped";
    fmt::print("{:>4}  {:>14.8g}  {:>14}  {:>13.6g}  {:>12.6g} {:+.6g}i\n", i + 1, m.frequency_hz, tau,
               m.damping_ratio, m.eigenvalue.real(), m.eigenvalue.imag());
    if (shapes) {
      std::string s;
      for (Eigen::Index k = 0; k < m.shape.size(); ++k) s += fmt::format(" {:.4g}", m.shape[k]);
      fmt::print("      shape:{}\n", s);
    }
  }
  if (!modal.real_eigenvalues.empty()) {
    std::string s;
    for (double r : modal.real_eigenvalues) s += fmt::format(" {:.6g}", r);
    fmt::print("real eigenvalues [1/s]:{}\n", s);
  }
}

// The pole map and shapes: DATA.json ({"description", "lengths", "runs": [{"damping", ...modes}]}) and the image.
std::string plot_modes(const std::string& arg, const ModelConfig& config, const nlohmann::json& runs) {
  const PlotTarget target = plot_target(arg, kModesPlot);
  const nlohmann::json data = {{"description", config.description}, {"lengths", config.whip.length}, {"runs", runs}};
  return draw_plot(target, kModesPlot, data);
}

void run_modes(const ModesOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  const bool chain = config.arm == ArmKind::none && !config.whip.spatial;
  std::string source = o.source;
  if (source == "auto") source = chain ? "analytic" : "engine";
  if (source == "analytic" && !chain)
    throw InputError("--source analytic needs a planar whip on a fixed pivot (--arm none, no --spatial): "
                     "use --source engine");
  check_dense_size(config.whip.nodes());  // the size budget, before a large model is built (>= 1 DOF a node)
  const int dof = config.build().nv;
  const std::vector<studies::DampingRun> runs = damping_runs(config, o.dampings, o.plot.has_value());
  std::vector<ModalAnalysis> modal;
  nlohmann::json results = nlohmann::json::array();  // [{"damping", ...modes_json}]
  for (const studies::DampingRun& r : runs) {
    modal.push_back(analyse(r.config, source));
    nlohmann::json j = modes_json(source, dof, modal.back());
    j["damping"] = r.damping;
    results.push_back(std::move(j));
  }
  // Without --dampings only the model's own b is printed (--plot alone adds runs to the figure only).
  const bool listed = !o.dampings.empty();
  const std::size_t own = listed ? 0 : runs.size() - 1;  // the unscaled run is the last
  if (o.json) {
    nlohmann::json j = listed ? nlohmann::json{{"runs", results}} : results[own];
    if (!listed) j.erase("damping");
    if (o.plot) j["plot"] = plot_modes(*o.plot, config, results);
    print_json(j);
    return;
  }
  for (std::size_t i = listed ? 0 : own; i < runs.size(); ++i) {
    if (listed) fmt::print("{}b = {:g} N m s/rad\n", i ? "\n" : "", runs[i].damping);
    print_modes(source, dof, modal[i], o.shapes);
  }
  if (o.plot) fmt::print("plot: {}\n", plot_modes(*o.plot, config, results));
}

}  // namespace

void register_modes(CLI::App& app) {
  auto o = std::make_shared<ModesOptions>();
  CLI::App* sub = app.add_subcommand("modes", "Linear modes about the hanging rest state (thesis ch. 5, appendix A)");
  add_model_options(*sub, o->model);
  sub->add_option("--source", o->source,
                  "analytic: appendix A matrices (fixed-pivot planar whip); engine: central differences of ABA "
                  "(any model); auto (default): analytic when it applies")
      ->check(CLI::IsMember({"auto", "analytic", "engine"}));
  sub->add_flag("--shapes", o->shapes, "Also print each mode shape (relative joint angles, largest entry 1)");
  add_dampings_option(*sub, o->dampings);
  add_plot_option(*sub, o->plot, "the pole map (figure 5-1, one marker per b) and the mode shapes", kModesPlot);
  add_json_flag(*sub, o->json, "{modes: [{frequency_hz, decay_time_s (null when undamped), damping_ratio, eigenvalue [re, im], shape}], real_eigenvalues} ({runs: [...]} with --dampings)");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_modes(*o); });
}

}  // namespace whip::cli
