// `whip energy`: chapter 4's energy-conservation study. For every N, a lossless
// planar chain on a fixed pivot is released from an angle (method 1, section
// 4.1.1) or excited by the pivot motion of eq. 4.1 (method 2, section 4.1.2);
// its energy E = kinetic + gravity (sum m g z, zero at the pivot) + spring is
// sampled at 50 Hz and summarised.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/integrator_options.hpp"
#include "apps/list_parse.hpp"
#include "apps/model_options.hpp"
#include "apps/number_option.hpp"
#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "dynamics/energy.hpp"
#include "integrators/simulation.hpp"

namespace whip::cli {
namespace {

struct EnergyOptions {
  std::string method, node_counts, out;
  std::optional<double> length, mass, stiffness, damping, angle, amplitude, start, width, duration;
  IntegratorCliOptions integrator;
  double energy_tolerance = 0.05;
  bool json = false;
};

struct Summary {
  int nodes = 0;
  std::string status = "ok", message;
  double E0 = 0, E_end = 0, E_rest = 0, drift_rel = 0, drift_rel_dynamic = 0, max_dev_rel = 0, trend_rel = 0,
         trend_stderr_rel = 0, wall_s = 0;
  long steps = 0, evaluations = 0;
};

// Rows from `first` on: E0 = E(first), deviations, and the least-squares trend.
void summarise(const Trajectory& tr, int first, Summary& s) {
  s.E0 = tr.total_energy(first);
  s.E_end = tr.total_energy(tr.rows - 1);
  const double scale = std::abs(s.E0);
  s.drift_rel = (s.E_end - s.E0) / scale;
  s.drift_rel_dynamic = (s.E_end - s.E0) / std::abs(s.E0 - s.E_rest);
  const int n = tr.rows - first;
  double mt = 0.0, me = 0.0;
  for (int r = first; r < tr.rows; ++r) {
    s.max_dev_rel = std::max(s.max_dev_rel, std::abs(tr.total_energy(r) - s.E0) / scale);
    mt += tr.t(r) / n;
    me += tr.total_energy(r) / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (int r = first; r < tr.rows; ++r) {
    sxx += (tr.t(r) - mt) * (tr.t(r) - mt);
    sxy += (tr.t(r) - mt) * (tr.total_energy(r) - me);
  }
  if (n < 3 || sxx <= 0.0) return;
  const double slope = sxy / sxx;
  double ss = 0.0;
  for (int r = first; r < tr.rows; ++r) {
    const double res = tr.total_energy(r) - me - slope * (tr.t(r) - mt);
    ss += res * res;
  }
  const double span = tr.t(tr.rows - 1) - tr.t(first);
  s.trend_rel = slope * span / scale;
  s.trend_stderr_rel = std::sqrt(ss / (n - 2) / sxx) * span / scale;
}

void write_series(const std::string& dir, const std::string& method, const Trajectory& tr, int nodes, double rest) {
  const std::string path = (std::filesystem::path(dir) / fmt::format("energy_{}_N{}.csv", method, nodes)).string();
  OutputFile f(path);
  f << csv_provenance_line(make_provenance(command_line()));
  f << "t,kinetic,gravity,spring,total,rest\n";  // rest: E of the chain hanging at rest
  for (int r = 0; r < tr.rows; ++r)
    f << fmt::format("{:.6f},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", tr.t(r), tr.samples(r, tr.col_kinetic()),
                     tr.samples(r, tr.col_gravity()), tr.samples(r, tr.col_spring()), tr.total_energy(r), rest);
  f.commit();
}

void run_energy(const EnergyOptions& o) {
  const bool excite = o.method == "excite";
  if (!excite && o.method != "release")
    throw InputError(fmt::format("--method '{}': expected release or excite", o.method));
  if (excite && o.angle) throw InputError("--angle with --method excite: expected it only for release");
  if (!excite && (o.amplitude || o.start || o.width))
    throw InputError("--amplitude/--start/--width with --method release: expected them only for excite");
  // Thesis defaults: release (l, m, k, b) = (0.1, 0.1, 0, 0), 0.3 rad, 60 s;
  // excite (0.1, 0.02, 0.05, 0), (A, t0, w) = (0.02, 1.5, 0.1), 300 s.
  const double l = o.length.value_or(0.1), m = o.mass.value_or(excite ? 0.02 : 0.1);
  const double k = o.stiffness.value_or(excite ? 0.05 : 0.0), b = o.damping.value_or(0.0);
  const double T = o.duration.value_or(excite ? 300.0 : 60.0);
  const double A = o.amplitude.value_or(0.02), t0 = o.start.value_or(1.5), w = o.width.value_or(0.1);
  std::vector<int> counts;
  for (double v : parse_list(o.node_counts, "--node-counts")) {
    if (v != std::floor(v) || v < 1 || v > max_nodes)
      throw InputError(fmt::format("--node-counts item {}: expected an integer 1 <= N <= {}", v, max_nodes));
    counts.push_back(static_cast<int>(v));
  }
  if (!(T > 0.0) || !std::isfinite(T)) throw InputError(fmt::format("--duration {}: expected a finite number > 0", T));
  if (excite && !(t0 + w < T)) throw InputError(fmt::format("--start {} + --width {}: expected to end before --duration {}", t0, w, T));
  const IntegratorOptions io = resolve_integrator(o.integrator);
  if (!o.out.empty()) create_output_folder(o.out);

  std::vector<Summary> runs;
  bool failed = false;
  for (int N : counts) {
    const Model model = build_model(WhipSpec::uniform(N, l, m, k, b), ArmKind::none);
    Inputs inputs;
    if (excite) inputs.base = std::make_shared<PivotExcitation>(A, t0, w);
    SimulationOptions so;
    so.duration = T;
    so.sample_rate = 50.0;
    so.energy_tolerance = o.energy_tolerance;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(N);
    if (!excite) q0[0] = o.angle.value_or(0.3);
    Simulator sim(model, inputs, io);
    const SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(N), so);
    Summary s;
    s.nodes = N;
    Data data(model);
    s.E_rest = energy(model, data, Eigen::VectorXd::Zero(N), Eigen::VectorXd::Zero(N)).total();
    s.wall_s = r.wall_s;
    s.steps = r.stats.steps;
    s.evaluations = r.stats.evaluations;
    const int first = excite ? static_cast<int>(std::lround((t0 + w) * 50.0)) : 0;
    if (!r.ok()) {
      failed = true;
      s.status = "diverged";
      s.message = r.message;
    }
    if (r.trajectory.rows > first + 1) summarise(r.trajectory, first, s);
    if (!o.out.empty()) write_series(o.out, o.method, r.trajectory, N, s.E_rest);
    if (!o.json)
      fmt::print("N = {:3d}: E0 {:.9f} J  drift_rel {:+.3e}  dynamic {:+.3e}  max_dev_rel {:.3e}  trend_rel {:+.3e} "
                 "+- {:.1e}  {:.2f} s{}\n",
                 N, s.E0, s.drift_rel, s.drift_rel_dynamic, s.max_dev_rel, s.trend_rel, s.trend_stderr_rel, s.wall_s,
                 r.ok() ? "" : "  " + r.message);
    runs.push_back(s);
  }
  if (o.json) {
    nlohmann::json j = {{"method", o.method}, {"integrator", to_string(io.kind)}, {"dt", io.dt}, {"duration", T}};
    j["runs"] = nlohmann::json::array();
    for (const Summary& s : runs) {
      nlohmann::json r = {{"nodes", s.nodes},        {"status", s.status},
                          {"E0", s.E0},              {"E_end", s.E_end},
                          {"E_rest", s.E_rest},      {"drift_rel", s.drift_rel},
                          {"drift_rel_dynamic", s.drift_rel_dynamic},
                          {"max_dev_rel", s.max_dev_rel}, {"trend_rel", s.trend_rel},
                          {"trend_stderr_rel", s.trend_stderr_rel}, {"steps", s.steps},
                          {"evaluations", s.evaluations}, {"wall_s", s.wall_s}};
      if (!s.message.empty()) r["message"] = s.message;
      j["runs"].push_back(r);
    }
    fmt::print("{}\n", j.dump());
  }
  if (failed) throw NumericalError("a run diverged (see its message above)");
}

}  // namespace

void register_energy(CLI::App& app) {
  auto o = std::make_shared<EnergyOptions>();
  CLI::App* sub = app.add_subcommand("energy", "Chapter 4's energy-drift study of a lossless chain, for several N");
  sub->add_option("--method", o->method, "release (method 1) or excite (method 2, eq. 4.1)")->required();
  sub->add_option("--node-counts", o->node_counts, "Node counts N, LIST of integers")->type_name("LIST")->required();
  const auto number = [&](const char* name, auto& out, const char* help) {
    add_number_option(*sub, name, out, help);
  };
  number("--length", o->length, "Link length l [m] (default 0.1)");
  number("--mass", o->mass, "Node mass m [kg] (default 0.1 release, 0.02 excite)");
  number("--stiffness", o->stiffness, "Joint spring k [N m/rad] (default 0 release, 0.05 excite)");
  number("--damping", o->damping, "Joint damper b [N m s/rad] (default 0)");
  number("--angle", o->angle, "release: initial angle of the straight chain [rad] (default 0.3)");
  number("--amplitude", o->amplitude, "excite: A [m] (default 0.02)");
  number("--start", o->start, "excite: t0 [s] (default 1.5)");
  number("--width", o->width, "excite: w [s] (default 0.1)");
  number("--duration", o->duration, "Simulated time [s] (default 60 release, 300 excite)");
  number("--energy-tolerance", o->energy_tolerance,
         "Divergence when |E - E0 - work| exceeds this times the energy scale (default 0.05; 0: off)");
  add_integrator_options(*sub, o->integrator);
  sub->add_option("--out", o->out, "Write each energy series as DIR/energy_<method>_N<N>.csv")->type_name("DIR");
  sub->add_flag("--json", o->json, "Print one JSON object {\"runs\": [{\"nodes\", \"E0\", \"drift_rel\", ...}]}");
  sub->callback([o] { run_energy(*o); });
}

}  // namespace whip::cli
