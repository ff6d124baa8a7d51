// `whip evaluate`: one whip-task simulation for given movement parameters
// (or, spatial, table 8.2's optimum for the target: --params thesis): L*, t*
// and the tip at the minimum; optionally the trajectory as CSV.
#include <chrono>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/list_parse.hpp"
#include "apps/task_options.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "optimize/task_settings.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

struct EvaluateOptions {
  TaskCliOptions task;
  std::string params;
  std::string trajectory;
  double trajectory_rate = 100.0;
  bool json = false;
};

// t, theta (arm), phi (zero-torque), tau (arm), elbow_{x,y,z}, hand_{x,y,z},
// node_k_{x,y,z}, tip_{x,y,z} (the shoulder is at the origin), target_{x,y,z},
// then every joint angle q_1..q_nv at full precision (the whole state replays).
class TrajectoryCsv {
 public:
  TrajectoryCsv(const std::string& path, const WhipTask& task)
      : out_(path), model_(&task.model()), data_(task.model()), target_(task.options().target) {
    const Model& model = task.model();
    out_ << csv_provenance_line(make_provenance(task_settings_text(task)));
    const int arm = model.summary.arm_dof;
    out_ << "t";
    for (int j = 0; j < arm; ++j) out_ << ",theta_" << j + 1;
    for (int j = 0; j < arm; ++j) out_ << ",phi_" << j + 1;
    for (int j = 0; j < arm; ++j) out_ << ",tau_" << j + 1;
    out_ << ",elbow_x,elbow_y,elbow_z,hand_x,hand_y,hand_z";
    for (int k = 0; k < model.summary.whip_nodes; ++k) out_ << fmt::format(",node{0}_x,node{0}_y,node{0}_z", k + 1);
    out_ << ",tip_x,tip_y,tip_z,target_x,target_y,target_z";
    for (int i = 0; i < model.nv; ++i) out_ << ",q_" << i + 1;
    out_ << "\n";
  }
  void write(const TaskSample& s) {
    const Model& m = *model_;
    const int arm = m.summary.arm_dof;
    forward_kinematics(m, data_, s.q);
    out_ << fmt::format("{:.6f}", s.t);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.q[j]);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.phi[j]);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.tau[j]);
    const int fore = m.summary.arm_bodies[1];
    point(data_.world_position[fore]);  // the elbow joint
    point(body_point(data_, fore, m.summary.hand_offset));
    for (int body : m.summary.node_bodies) point(body_point(data_, body, m.inertia[body].com));
    point(tip_position(m, data_));
    point(target_);
    for (int i = 0; i < m.nv; ++i) out_ << fmt::format(",{:.17g}", s.q[i]);
    out_ << "\n";
  }
  void commit() { out_.commit(); }

 private:
  void point(const Vec3& p) { out_ << fmt::format(",{:.12g},{:.12g},{:.12g}", p.x(), p.y(), p.z()); }

  OutputFile out_;
  const Model* model_;
  Data data_;
  Vec3 target_;
};

void run_evaluate(const EvaluateOptions& o) {
  const ResolvedTask r = resolve_task(o.task);
  const WhipTask& task = *r.task;
  const bool thesis = o.params == "thesis";
  if (thesis && task.space().family != MovementFamily::single)
    throw InputError("--params thesis: expected --movement single (table 8.2 holds single movements)");
  if (thesis && (task.kind() != TaskKind::spatial || !o.task.target.empty()))
    throw InputError("--params thesis: expected --task spatial with --target-index 1|2|3 (table 8.2), not --target");
  const ThesisOptimum table = thesis ? thesis_spatial_optimum(o.task.target_index) : ThesisOptimum{};
  const Eigen::VectorXd params =
      thesis ? table.params_vector()
             : parse_vector(o.params, "--params", task.parameter_count(),
                            fmt::format("{} {} movement parameters ({})", to_string(task.kind()),
                                        to_string(task.space().family), fmt::join(task.parameter_names(), ",")));
  std::unique_ptr<TrajectoryCsv> csv;
  TaskSampleFn sample;
  int every = 1;
  if (!o.trajectory.empty()) {
    if (!(o.trajectory_rate > 0.0)) throw InputError(fmt::format("--trajectory-rate {}: expected > 0", o.trajectory_rate));
    csv = std::make_unique<TrajectoryCsv>(o.trajectory, task);
    every = std::max(1, static_cast<int>(std::lround(1.0 / (o.trajectory_rate * task.options().integrator.dt))));
    sample = [&csv](const TaskSample& s) { csv->write(s); };
  }
  const auto start = std::chrono::steady_clock::now();
  const TaskEvaluation e = task.evaluate(params, sample, every);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!e.ok) throw NumericalError(fmt::format("evaluation failed: {}", e.message));
  if (csv) csv->commit();
  const Vec3& target = task.options().target;
  if (o.json) {
    nlohmann::json j = {{"L_star", e.L_star},
                        {"t_star", e.t_star},
                        {"L_star_continuous", e.L_star_continuous},
                        {"t_star_continuous", e.t_star_continuous},
                        {"movement", to_string(task.space().family)},
                        {"names", task.parameter_names()},
                        {"tip_at_min", {e.tip_at_min.x(), e.tip_at_min.y(), e.tip_at_min.z()}},
                        {"target", {target.x(), target.y(), target.z()}},
                        {"params", std::vector<double>(params.data(), params.data() + params.size())},
                        {"task", to_string(task.kind())},
                        {"integrator", to_string(task.options().integrator.kind)},
                        {"dt", task.options().integrator.dt},
                        {"steps", e.steps},
                        {"wall_s", wall},
                        {"time_convention", "the state after step k has time k*dt"}};
    if (thesis) j["thesis_L_star"] = table.L_star;
    j["provenance"] = to_json(make_provenance(task_settings_text(task)));
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("task {} ({}), {} at dt = {:g}\n", to_string(task.kind()), r.model_description,
             to_string(task.options().integrator.kind), task.options().integrator.dt);
  fmt::print("L*  = {:.6f} m   (minimum tip-to-target distance)\n", e.L_star);
  if (thesis) fmt::print("      table 8.2 gives {:.6f} m for target {}\n", table.L_star, o.task.target_index);
  fmt::print("t*  = {:.4f} s   (state after step k has time k*dt)\n", e.t_star);
  fmt::print("L*c = {:.6f} m at t = {:.6f} s   (closest approach between steps, interpolated)\n", e.L_star_continuous,
             e.t_star_continuous);
  fmt::print("tip = ({:.6f}, {:.6f}, {:.6f}) m, target ({:.4f}, {:.4f}, {:.4f}) m\n", e.tip_at_min.x(),
             e.tip_at_min.y(), e.tip_at_min.z(), target.x(), target.y(), target.z());
  fmt::print("{} steps in {:.3f} s ({:.3f} us/step)\n", e.steps, wall, 1e6 * wall / static_cast<double>(e.steps));
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand("evaluate", "One whip-task simulation: L*, t* and the tip at the minimum");
  add_task_options(*sub, o->task);
  sub->add_option("--params", o->params,
                  "Movement parameters (--movement single): planar phi_1i,phi_2i,phi_1f,phi_2f,D; spatial phi_i (4), phi_f (4), "
                  "D; the other families' in docs/results.md; or "
                  "'thesis': table 8.2's optimum for --target-index (spatial)")
      ->type_name("LIST")
      ->required();
  sub->add_option("--trajectory", o->trajectory, "Write the trajectory CSV here")->type_name("FILE.csv");
  sub->add_option("--trajectory-rate", o->trajectory_rate, "Trajectory sample rate [Hz] (default 100)");
  sub->add_flag("--json", o->json, "Print one JSON object {L_star, t_star, tip_at_min, ...}");
  sub->callback([o] { run_evaluate(*o); });
}

}  // namespace whip::cli
