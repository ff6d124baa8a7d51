#include "apps/studies/energy_study.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "apps/studies/energy_records.hpp"
#include "core/builders.hpp"
#include "core/checked_number.hpp"
#include "core/io/folder_lock.hpp"
#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/size_budget.hpp"
#include "dynamics/energy.hpp"
#include "integrators/inputs.hpp"
#include "optimize/task_settings.hpp"

namespace whip::studies {
namespace {

constexpr double kSampleRate = 50.0;  // the thesis's energy samples per second

// Rows from `first` on: E0 = E(first), deviations, and the least-squares trend.
void summarise(const Trajectory& tr, int first, EnergyRun& s) {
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

void write_series(const std::string& dir, const char* method, const Trajectory& tr, int nodes, double rest,
                  const std::string& settings) {
  const std::string path = (std::filesystem::path(dir) / fmt::format("energy_{}_N{}.csv", method, nodes)).string();
  OutputFile f(path);
  f << csv_provenance_line(make_provenance(settings));
  f << "t,kinetic,gravity,spring,total,rest\n";  // rest: E of the chain hanging at rest
  for (int r = 0; r < tr.rows; ++r)
    f << fmt::format("{:.6f},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", tr.t(r), tr.samples(r, tr.col_kinetic()),
                     tr.samples(r, tr.col_gravity()), tr.samples(r, tr.col_spring()), tr.total_energy(r), rest);
  f.commit();
}

void check_options(const EnergyStudyOptions& o, double T, double t0, double w) {
  const bool excite = o.method == EnergyMethod::excite;
  if (excite && o.angle) throw InputError("release angle with the excite method: expected it only for release");
  if (!excite && (o.amplitude || o.start || o.width))
    throw InputError("pulse amplitude/start/width with the release method: expected them only for excite");
  for (int N : o.node_counts)
    if (N < 1) throw InputError(fmt::format("node count {}: expected an integer N >= 1", N));
  check_positive(T, "duration");
  if (excite && !(t0 + w < T))
    throw InputError(fmt::format("pulse start {} + width {}: expected to end before the duration {}", t0, w, T));
  // The study's whole work before it starts: N x steps summed over the node counts (CVODE counted at h = 1e-4).
  const double h = o.integrator.kind == IntegratorKind::cvode ? 1e-4 : o.integrator.dt;
  double work = 0.0;
  for (int N : o.node_counts) work += static_cast<double>(N) * (T / h);
  check_total_work(work, fmt::format("the energy study's work over {} node counts (duration {:g} / dt {:g} steps each)",
                                     o.node_counts.size(), T, h));
}

}  // namespace

EnergyMethod parse_energy_method(const std::string& name) {
  if (name == "release") return EnergyMethod::release;
  if (name == "excite") return EnergyMethod::excite;
  throw InputError(fmt::format("method '{}': expected release or excite", name));
}

const char* to_string(EnergyMethod method) { return method == EnergyMethod::excite ? "excite" : "release"; }

bool EnergyStudyResult::all_ok() const {
  for (const EnergyRun& r : runs)
    if (!r.ok) return false;
  return true;
}

EnergyStudyResult run_energy_study(const EnergyStudyOptions& o, const std::function<void(const EnergyRun&)>& on_run) {
  const bool excite = o.method == EnergyMethod::excite;
  const double l = o.length.value_or(0.1), m = o.mass.value_or(excite ? 0.02 : 0.1);
  const double k = o.stiffness.value_or(excite ? 0.05 : 0.0), b = o.damping.value_or(0.0);
  const double T = o.duration.value_or(excite ? o.default_excite_duration : o.default_release_duration);
  const double A = o.amplitude.value_or(ExcitationDefaults::amplitude), t0 = o.start.value_or(ExcitationDefaults::start),
               w = o.width.value_or(ExcitationDefaults::width);
  check_options(o, T, t0, w);
  if ((o.resume || o.force) && o.series_dir.empty())
    throw InputError("resume or force without an output directory: expected the folder of the study");
  // The settings that change a run's results (not the node counts: each N is its own record).
  const std::string settings =
      fmt::format("# setting method {}\n# setting chain l {} m {} k {} b {}\n# setting T {}\n", to_string(o.method), l,
                  m, k, b, T) +
      (excite ? fmt::format("# setting pulse A {} t0 {} w {}\n", A, t0, w)
              : fmt::format("# setting angle {}\n", o.angle.value_or(o.default_angle))) +
      "# setting " + integrator_settings_text(o.integrator);
  std::optional<FolderLock> lock;
  if (!o.series_dir.empty()) {
    create_output_folder(o.series_dir);
    lock.emplace(o.series_dir);  // against a second study writing into the folder
    open_energy_folder(o.series_dir, settings, o.resume, o.force);
  }
  EnergyStudyResult result{o.method, o.integrator, T, {}};
  for (int N : o.node_counts) {
    const std::string record = o.series_dir.empty() ? "" : energy_record_path(o.series_dir, o.method, N);
    if (o.resume) {
      if (const std::optional<EnergyRun> done = read_energy_record(record, settings)) {
        if (on_run) on_run(*done);
        result.runs.push_back(*done);
        continue;
      }
    }
    const Model model = build_model(WhipSpec::uniform(N, l, m, k, b), ArmKind::none);
    Inputs inputs;
    if (excite) inputs.base = std::make_shared<PivotExcitation>(A, t0, w);
    SimulationOptions so;
    so.duration = T;
    so.sample_rate = kSampleRate;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(N);
    if (!excite) q0[0] = o.angle.value_or(o.default_angle);
    Simulator sim(model, inputs, o.integrator);
    const SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(N), so);
    EnergyRun s;
    s.nodes = N;
    Data data(model);
    s.E_rest = energy(model, data, Eigen::VectorXd::Zero(N), Eigen::VectorXd::Zero(N)).total();
    s.wall_s = r.wall_s;
    s.steps = r.stats.steps;
    s.evaluations = r.stats.evaluations;
    const int first = excite ? static_cast<int>(std::lround((t0 + w) * kSampleRate)) : 0;
    if (!r.ok()) {
      s.ok = false;
      s.message = r.failure->message;
    }
    if (r.trajectory.rows > first + 1) summarise(r.trajectory, first, s);
    if (!o.series_dir.empty()) {
      write_series(o.series_dir, to_string(o.method), r.trajectory, N, s.E_rest, settings);
      write_energy_record(record, s, settings);  // after the series: a record means the run is complete
    }
    if (on_run) on_run(s);
    result.runs.push_back(s);
  }
  return result;
}

}  // namespace whip::studies
