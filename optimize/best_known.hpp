// The best known movement of every task x movement family
// (data/movements/best_known.json, embedded): what `whip results` reruns and
// the results table in docs/results.md is made of.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip {

struct BestKnown {
  std::string task, whip;  // "planar" | "spatial"; a preset name
  int target = 1;          // spatial target index (1 for planar)
  std::string movement;    // single | two | oscillation
  std::vector<double> params;
  double L_star = 0.0;             // as stored: the rerun must reproduce it
  double L_star_continuous = 0.0;  // closest approach between steps, as stored
  double L_star_half_step = 0.0;   // the same movement at h / 2, as stored
  // The verification columns (issue 34), written by scripts/verify-best-known.py
  // from the CLI; NaN where absent. cvode: closest approach between outputs,
  // CVODE rtol 1e-10, atol 1e-12; converged: --accuracy converged's L*; r002:
  // planar, node spheres r = 0.02 m (r001: 0.01 m); mujoco_contacts: MuJoCo 2.2 on the
  // authors' MJCF file with contacts on (null where the project has no file).
  double L_star_cvode = std::nan(""), L_star_converged = std::nan("");
  double L_star_r001 = std::nan(""), L_star_r002 = std::nan(""), L_star_mujoco_contacts = std::nan("");
  // True when the entry was found in the converged task: L_star is then its
  // converged L*, and it must agree with L_star_cvode within converged_tolerance.
  bool converged = false;
  int evaluations = 0;             // evaluations the search that found it used
  std::string method;              // how it was found, e.g. "direct-l 600 + bobyqa 300"
  Eigen::VectorXd params_vector() const {
    return Eigen::Map<const Eigen::VectorXd>(params.data(), static_cast<Eigen::Index>(params.size()));
  }
};

// How far a converged entry's L* may lie from CVODE's [m] (issue 34: 0.05 mm).
constexpr double converged_tolerance = 5e-5;

std::vector<BestKnown> best_known_results();

}  // namespace whip
