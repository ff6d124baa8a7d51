// `whip modes`: the linear modes about the hanging rest state (thesis ch. 5,
// appendix A): frequency, decay time, damping ratio and shape of each
// underdamped mode, and the real (overdamped) eigenvalues.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/model_options.hpp"
#include "core/error.hpp"
#include "dynamics/linearization.hpp"

namespace whip::cli {
namespace {

struct ModesOptions {
  ModelOptions model;
  std::string source = "auto";
  bool json = false;
  bool shapes = false;
};

void run_modes(const ModesOptions& o) {
  const ModelConfig config = resolve_model(o.model);
  const Model model = config.build();
  const bool chain = config.arm == ArmKind::none && !config.whip.spatial;
  std::string source = o.source;
  if (source == "auto") source = chain ? "analytic" : "engine";
  if (source == "analytic" && !chain)
    throw InputError("--source analytic needs a planar whip on a fixed pivot (--arm none, no --spatial): "
                     "use --source engine");
  ModalAnalysis modal;
  try {
    const Linearization lin = source == "analytic" ? linearize_analytic(config.whip, -model.gravity.z())
                                                   : linearize_engine(model);
    modal = modal_analysis(lin);
  } catch (const LinearizationError& e) {
    throw NumericalError(e.what());
  }

  if (o.json) {
    nlohmann::json modes = nlohmann::json::array();
    for (const Mode& m : modal.modes) {
      nlohmann::json jm = {{"frequency_hz", m.frequency_hz},
                           {"decay_time_s", nullptr},
                           {"damping_ratio", m.damping_ratio},
                           {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                           {"shape", std::vector<double>(m.shape.data(), m.shape.data() + m.shape.size())}};
      if (std::isfinite(m.decay_time_s)) jm["decay_time_s"] = m.decay_time_s;
      modes.push_back(std::move(jm));
    }
    const nlohmann::json j = {{"source", source},
                              {"dof", model.nv},
                              {"undamped", modal.undamped},
                              {"modes", modes},
                              {"real_eigenvalues", modal.real_eigenvalues}};
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{} linearisation about rest, {} DOF: {} underdamped modes, {} real eigenvalues\n", source, model.nv,
             modal.modes.size(), modal.real_eigenvalues.size());
  fmt::print("{:>4}  {:>14}  {:>14}  {:>13}  {:>26}\n", "mode", "frequency [Hz]", "decay time [s]", "damping ratio",
             "eigenvalue [1/s]");
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    const Mode& m = modal.modes[i];
    const std::string tau = std::isfinite(m.decay_time_s) ? fmt::format("{:.8g}", m.decay_time_s) : "undamped";
    fmt::print("{:>4}  {:>14.8g}  {:>14}  {:>13.6g}  {:>12.6g} {:+.6g}i\n", i + 1, m.frequency_hz, tau,
               m.damping_ratio, m.eigenvalue.real(), m.eigenvalue.imag());
    if (o.shapes) {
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

}  // namespace

void register_modes(CLI::App& app) {
  auto o = std::make_shared<ModesOptions>();
  CLI::App* sub =
      app.add_subcommand("modes", "Linear modes about the hanging rest state (thesis ch. 5, appendix A)");
  add_model_options(*sub, o->model);
  sub->add_option("--source", o->source,
                  "analytic: appendix A matrices (fixed-pivot planar whip); engine: central differences of ABA "
                  "(any model); auto (default): analytic when it applies")
      ->check(CLI::IsMember({"auto", "analytic", "engine"}));
  sub->add_flag("--shapes", o->shapes, "Also print each mode shape (relative joint angles, largest entry 1)");
  sub->add_flag("--json", o->json,
                "Print one JSON object {\"modes\":[{frequency_hz, decay_time_s (null when undamped), damping_ratio, "
                "eigenvalue [re, im], shape}], \"real_eigenvalues\"}");
  sub->callback([o] { run_modes(*o); });
}

}  // namespace whip::cli
