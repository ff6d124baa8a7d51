// Operations on configurations q (size nq) with velocities qd (size nv), as
// Pinocchio's neutral / integrate: for a hinge q_i is an angle and its rate is
// qd_i; a direction node's q is its unit quaternion Q = (w, x, y, z) and its
// rates are (u1, u2) (core/direction_node.hpp); a ball joint's q is its Q and
// its rates the body angular velocity (u1, u2, u3) (core/ball_joint.hpp). None of these allocate.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// The rest state: every hinge at 0, every direction node at Q = (1, 0, 0, 0) (along its parent's link).
Eigen::VectorXd neutral_configuration(const Model& model);

// q <- q (+) h qd: a hinge angle q + h qd, a direction node's Q <- Q (x) exp(h w_b / 2)
// (the exact rotation at the constant perpendicular angular velocity w_b).
void integrate_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const VectorRef& qd, double h);

// dq/dt (size nq): qd for a hinge, Q' = 1/2 Q (x) (0, w_b) for a direction node.
void configuration_rate(const Model& model, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> rate);

// v (size nv): the rate that turns q0 into q1 in unit time (q1 = q0 (+) v), joint by
// joint (core/joint_configuration.hpp: a direction node drops a twist about its link).
void difference_configuration(const Model& model, const VectorRef& q0, const VectorRef& q1,
                              Eigen::Ref<Eigen::VectorXd> v);

// Puts each direction node's Q back on the unit sphere (after a step in R^4).
void normalize_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

// Throws InputError unless q has nq finite numbers and every direction node's
// Q is a unit quaternion to 1e-9 (`what` names q in the message).
void check_configuration(const Model& model, const VectorRef& q, const char* what);

// The largest |1 - |Q|| over the direction nodes (0 without any).
double direction_norm_error(const Model& model, const VectorRef& q);

// Names of the q entries: "q<k>" (k = 1 + index in q) for a hinge, "quat<n>_w",
// "quat<n>_x", "quat<n>_y", "quat<n>_z" for the n-th direction node (1-based),
// "ball<n>_w" … "ball<n>_z" for the n-th ball joint.
std::vector<std::string> configuration_names(const Model& model);
// Names of the qd entries: "qd<k>" for a hinge, "quat<n>_u1", "quat<n>_u2" for a
// direction node, "ball<n>_wx" … "ball<n>_wz" for a ball joint.
std::vector<std::string> velocity_names(const Model& model);

// True when q is nv plain angles (every joint a hinge): q += h qd holds, as the
// variational and IMEX schemes and the continuous closest approach need.
bool vector_configuration(const Model& model);

// The model's joints by kind, e.g. "7 hinge(s), 1 ball joint(s)", for messages.
std::string joint_kinds_text(const Model& model);

// A direction node's first body (the one that owns its d in q).
inline bool is_direction_first(const Model& model, int i) {
  return model.joint[i].kind == JointKind::direction_first;
}

}  // namespace whip
