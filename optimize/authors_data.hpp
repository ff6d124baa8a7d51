// The authors' later work, read from their repository
// (mosesnah-shared/whip-project-targeting, BSD-3; data/movements/authors.json,
// embedded): the targets T4-T6 of models/3D_model_w_whip_T4..T6.xml, their
// movements (the rows of mov_arrs in main_whip_sensitivity.py, targets 1-6)
// and their hit criterion (modules/objectives.py, DistFromTip2Target, tol 15).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/spatial.hpp"

namespace whip {

// Spatial target indices: 1-3 the thesis's (table 8.2, R = full reach + 0.01),
// 4-6 the authors' later ones (at full reach).
constexpr int first_authors_target = 4, last_target_index = 6;

// The authors' target 4, 5 or 6 (geom_target's pos in their file, as printed
// there); InputError for another index.
Vec3 authors_target(int target_index);

// The authors' movement for spatial target 1..6 (phi_i x 4, phi_f x 4, D);
// InputError for another index.
Eigen::VectorXd authors_movement(int target_index);

// Their hit: the smallest distance from the target to the last `nodes` whip
// nodes (mass centres) over the run is at most `radius` (the target sphere's
// 0.03 m plus the node sphere's 0.02 m).
struct HitCriterion {
  int nodes = 15;
  double radius = 0.05;
};
HitCriterion authors_hit_criterion();

}  // namespace whip
