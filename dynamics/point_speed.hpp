// The speed of a body point from one outward velocity pass in the model's
// representation (RBDA eq. 5.7, v_i = X_i v_p + S_i qd_i, over the joint traits):
// no world rotations, no Jacobian. |v| is the same in every frame, so the
// body-frame velocity of the point, v_lin + w x local, gives the speed. The
// tip-speed observer's per-step cost (optimize/tip_speed.cpp).
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// |velocity of `local` (body frame) on `body`| at (q, qd), the pivot at rest.
// Uses data's body scratch of the passes (not the stages). q, qd of the wrong
// size, or a Data of another model, throw InputError.
double point_speed(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, int body,
                   const Vec3& local);

}  // namespace whip
