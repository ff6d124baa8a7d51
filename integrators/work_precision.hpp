// The work-precision study (`whip integrators`): chapter 4's release case (a
// lossless planar chain on a fixed pivot, released from the straight chain at
// an angle) integrated to T by each scheme at several step sizes (tolerances
// for CVODE). For every run: the wall time of the bare integration (reset +
// advance_to(T), best of a few repeats), the integrator statistics, the
// maximum energy error over samples at a fixed rate, and the tip-position
// error at T against a converged reference (RK4 at a tiny step, cross-checked
// against CVODE Adams at a tight tolerance). It only composes existing pieces
// (make_integrator, Simulator, forward kinematics).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model.hpp"
#include "core/spatial.hpp"
#include "integrators/integrator.hpp"

namespace whip {

struct WorkPrecisionCase {
  int nodes = 10;
  double length = 0.1, mass = 0.1, stiffness = 0.0, damping = 0.0;
  double angle = 0.3;        // the first joint; the rest are 0, all at rest
  double duration = 3.0;     // T
  double sample_rate = 100;  // Hz, for the energy error
  void validate() const;     // throws InputError naming the value
};

// A labelled scheme: "semi-implicit-euler", "symplectic", "rk4", "cvode-bdf" or "cvode-adams".
struct WorkPrecisionConfig {
  std::string label;
  IntegratorOptions options;
};

// `label` as above, with the step h (fixed-step schemes) or rtol, atol (CVODE).
WorkPrecisionConfig work_precision_config(const std::string& label, double h, double rtol, double atol);

struct WorkPrecisionRun {
  WorkPrecisionConfig config;
  bool ok = true;
  std::string message;             // why it failed
  IntegratorStats stats;
  double wall_s = 0.0;             // best of the repeats: reset + advance_to(T)
  int repeats = 0;
  double max_energy_error = 0.0;   // max |E(t) - E(0)| [J] over the samples
  double max_energy_error_rel = 0.0;  // the same over |E(0)|
  double max_energy_error_dynamic = 0.0;  // the same over E(0) - E_rest (the chain's dynamic energy)
  Vec3 tip = Vec3::Zero();         // world tip position at T
  double tip_error = 0.0;          // |tip - reference tip| [m] (set by the caller)
};

Model work_precision_model(const WorkPrecisionCase& c);

// One configuration: the timed bare runs (at most `repeats`, fewer once they
// have taken about a second), then one sampled Simulator run for the energy error.
WorkPrecisionRun run_work_precision(const Model& model, const WorkPrecisionCase& c, const WorkPrecisionConfig& config,
                                    int repeats = 3);

// The cheapest run (by wall time) of `label` whose tip error is at most
// `target`; -1 when none reaches it.
int cheapest_reaching(const std::vector<WorkPrecisionRun>& runs, const std::string& label, double target);

}  // namespace whip
