// The best known movement of every task x movement family
// (data/movements/best_known.json, embedded): what `whip results` reruns and
// the results table in docs/results.md is made of.
#pragma once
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
  int evaluations = 0;             // evaluations the search that found it used
  std::string method;              // how it was found, e.g. "direct-l 600 + bobyqa 300"
  Eigen::VectorXd params_vector() const {
    return Eigen::Map<const Eigen::VectorXd>(params.data(), static_cast<Eigen::Index>(params.size()));
  }
};

std::vector<BestKnown> best_known_results();

}  // namespace whip
