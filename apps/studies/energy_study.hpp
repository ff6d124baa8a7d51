// Chapter 4's energy-conservation study. For every N, a lossless planar chain
// on a fixed pivot is released from an angle (method 1, section 4.1.1) or
// excited by the pivot motion of eq. 4.1 (method 2, section 4.1.2); its energy
// E = kinetic + gravity (sum m g z, zero at the pivot) + spring is sampled at
// 50 Hz and summarised: the relative drift, the largest deviation and the
// least-squares trend (excite: from the end of the pulse on).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "integrators/integrator.hpp"
#include "integrators/simulation.hpp"

namespace whip::studies {

enum class EnergyMethod { release, excite };
// "release" or "excite"; throws InputError otherwise.
EnergyMethod parse_energy_method(const std::string& name);
const char* to_string(EnergyMethod method);

// Unset values take the thesis's defaults: release (l, m, k, b) = (0.1, 0.1, 0,
// 0), angle 0.3 rad, 60 s; excite (0.1, 0.02, 0.05, 0), (A, t0, w) = (0.02, 1.5,
// 0.1), 300 s.
struct EnergyStudyOptions {
  EnergyMethod method = EnergyMethod::release;
  std::vector<int> node_counts;  // N of each run, 1 <= N
  std::optional<double> length, mass, stiffness, damping, angle, amplitude, start, width, duration;
  // The defaults of angle and duration (amplitude, start, width: ExcitationDefaults, integrators/inputs.hpp).
  static constexpr double default_angle = 0.3, default_release_duration = 60.0, default_excite_duration = 300.0;
  IntegratorOptions integrator;
  std::string series_dir;          // when set: DIR/energy_<method>_N<N>.csv per run (apps/studies/energy_records.hpp)
  bool resume = false;             // continue series_dir: the runs with a record are replayed, not simulated
  bool force = false;              // replace the energy files already in series_dir
};

struct EnergyRun {
  int nodes = 0;
  bool ok = true;
  std::string message;  // why it diverged
  double E0 = 0, E_end = 0, E_rest = 0, drift_rel = 0, drift_rel_dynamic = 0, max_dev_rel = 0, trend_rel = 0,
         trend_stderr_rel = 0, wall_s = 0;
  long steps = 0, evaluations = 0;
};

struct EnergyStudyResult {
  EnergyMethod method = EnergyMethod::release;
  IntegratorOptions integrator;
  double duration = 0.0;
  std::vector<EnergyRun> runs;
  bool all_ok() const;
};

// Throws InputError for bad options (naming the quantity). A diverging run is
// reported in its EnergyRun (ok = false), not thrown. `on_run` sees each run as
// it completes.
EnergyStudyResult run_energy_study(const EnergyStudyOptions& options,
                                   const std::function<void(const EnergyRun&)>& on_run = {});

}  // namespace whip::studies
