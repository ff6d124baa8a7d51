// The configuration rules of each joint kind, as Pinocchio's joint models supply
// neutral / integrate / difference: one rules type per kind of joint, and one
// visitor. The passes' traits (dynamics/joint_traits.hpp) give the same kinds
// their motion algebra; these give their coordinates. dynamics/configuration.hpp
// loops over them; the integrators, the task, the CLI and Python call it and
// never branch on a kind.
//
// A joint owns a block of q (nq numbers) and of qd (nv numbers), both held by
// its first body (Joint::iq; the body index for qd). Interface of a rules type:
//   name, mjcf           its name in messages, and its MJCF joint type (nullptr: none)
//   nq, nv, vector       block sizes; vector: q is nv plain angles (q += h qd holds)
//   neutral(q)           the rest configuration
//   integrate(q, v, h)   q <- q (+) h v, the exact step at the constant rate v
//   rate(q, v, dq)       dq/dt (nq numbers)
//   difference(a, b, v)  the rate that integrate(a, v, 1) turns into b
//   normalize(q)         back onto the configuration manifold
//   norm_error(q)        the distance from it (|1 - |Q|| for a quaternion)
//   spring_energy(q, k)  the joint spring's energy
//   body_rate(v)         (rotations only) the body angular velocity of the rates v
//   q_name(p, i, n), v_name(p, i, n)  the name of entry p of the block at index i in q (qd),
//                        the n-th joint of its kind (1-based, Joint::slot + 1)
// Adding a joint type touches: its rules here (and a case in visit_joint_rules),
// its pass traits (dynamics/*_traits.hpp, a case in dynamics/joint_visitor.hpp),
// JointKind (core/model.hpp), derive_constants (core/model.cpp), and its tests.
#pragma once
#include <cmath>
#include <string>

#include "core/ball_joint.hpp"
#include "core/direction_node.hpp"
#include "core/model.hpp"

namespace whip::joints {

struct HingeRules {
  static constexpr const char* name = "hinge";
  static constexpr const char* mjcf = "hinge";
  static constexpr int nq = 1, nv = 1;
  static constexpr bool vector = true;
  static void neutral(double* q) { q[0] = 0.0; }
  static void integrate(double* q, const double* v, double h) { q[0] += h * v[0]; }
  static void rate(const double*, const double* v, double* dq) { dq[0] = v[0]; }
  static void difference(const double* a, const double* b, double* v) { v[0] = b[0] - a[0]; }
  static void normalize(double*) {}
  static double norm_error(const double*) { return 0.0; }
  static double spring_energy(const double* q, double k) { return 0.5 * k * q[0] * q[0]; }  // 1/2 k q^2
  static std::string q_name(int, int iq, int) { return "q" + std::to_string(iq + 1); }
  static std::string v_name(int, int iv, int) { return "qd" + std::to_string(iv + 1); }
};

namespace detail {
inline Vec4 quaternion(const double* q) { return Vec4(q[0], q[1], q[2], q[3]); }
inline void store(const Vec4& Q, double* q) {
  for (int r = 0; r < 4; ++r) q[r] = Q[r];
}
inline void normalize4(double* q) { store(quaternion(q).normalized(), q); }
inline double norm_error4(const double* q) { return std::abs(quaternion(q).norm() - 1.0); }
// log(a^-1 (x) b) as a body rotation vector: the rate that turns a into b in unit time.
inline Vec3 relative_log(const double* a, const double* b) {
  const Vec4 A = quaternion(a);
  return quaternion_log(quaternion_product(Vec4(A[0], -A[1], -A[2], -A[3]), quaternion(b)));
}
inline const char* const quaternion_parts[4] = {"w", "x", "y", "z"};
}  // namespace detail

// A direction node (core/direction_node.hpp): Q = (w, x, y, z), rates (u1, u2)
// with the body rate w_b = (u1, -u2, 0). MJCF has no such joint.
struct DirectionRules {
  static constexpr const char* name = "direction node";
  static constexpr const char* mjcf = nullptr;
  static constexpr int nq = 4, nv = 2;
  static constexpr bool vector = false;
  static void neutral(double* q) { detail::store(Vec4(1.0, 0.0, 0.0, 0.0), q); }
  static void integrate(double* q, const double* v, double h) { detail::store(direction_step(q, v[0], v[1], h), q); }
  static void rate(const double* q, const double* v, double* dq) { detail::store(direction_rate(q, v[0], v[1]), dq); }
  // Exact when b is a turn of a without twist about the link (as every
  // integrate(a, v, h) is); otherwise the twist is dropped.
  static void difference(const double* a, const double* b, double* v) {
    const Vec3 w = detail::relative_log(a, b);
    v[0] = w.x();
    v[1] = -w.y();
  }
  static void normalize(double* q) { detail::normalize4(q); }
  static double norm_error(const double* q) { return detail::norm_error4(q); }
  static Vec3 body_rate(const double* v) { return Vec3(v[0], -v[1], 0.0); }
  static double spring_energy(const double* q, double k) {  // 1/2 k theta^2, theta the link's angle
    const double theta = direction_angle(q);
    return 0.5 * k * theta * theta;
  }
  static std::string q_name(int p, int, int n) { return "quat" + std::to_string(n) + "_" + detail::quaternion_parts[p]; }
  static std::string v_name(int p, int, int n) { return "quat" + std::to_string(n) + (p == 0 ? "_u1" : "_u2"); }
};

// A ball joint (core/ball_joint.hpp): Q = (w, x, y, z), rates the body angular
// velocity. Its stiffness acts through the controller (eq. 8.1), not as a spring.
struct BallRules {
  static constexpr const char* name = "ball joint";
  static constexpr const char* mjcf = "ball";
  static constexpr int nq = 4, nv = 3;
  static constexpr bool vector = false;
  static void neutral(double* q) { detail::store(Vec4(1.0, 0.0, 0.0, 0.0), q); }
  static void integrate(double* q, const double* v, double h) {
    detail::store(ball_step(q, Vec3(v[0], v[1], v[2]), h), q);
  }
  static void rate(const double* q, const double* v, double* dq) {
    detail::store(ball_rate(q, Vec3(v[0], v[1], v[2])), dq);
  }
  static void difference(const double* a, const double* b, double* v) {
    const Vec3 w = detail::relative_log(a, b);
    for (int r = 0; r < 3; ++r) v[r] = w[r];
  }
  static void normalize(double* q) { detail::normalize4(q); }
  static double norm_error(const double* q) { return detail::norm_error4(q); }
  static Vec3 body_rate(const double* v) { return Vec3(v[0], v[1], v[2]); }
  static double spring_energy(const double*, double) { return 0.0; }
  static std::string q_name(int p, int, int n) { return "ball" + std::to_string(n) + "_" + detail::quaternion_parts[p]; }
  static std::string v_name(int p, int, int n) { return "ball" + std::to_string(n) + "_w" + detail::quaternion_parts[p + 1]; }
};

// f(rules, joint, body) for each joint, at the body that owns its blocks (a
// direction node's or ball joint's first body; every hinge), in body order.
template <class F>
void visit_joint_rules(const Model& model, F&& f) {
  for (int i = 0; i < model.nv; ++i) {
    const Joint& j = model.joint[static_cast<std::size_t>(i)];
    switch (j.kind) {
      case JointKind::direction_first: f(DirectionRules{}, j, i); break;
      case JointKind::ball_first: f(BallRules{}, j, i); break;
      case JointKind::direction_second:
      case JointKind::ball_second:
      case JointKind::ball_third: break;  // their first body owns the blocks
      default: f(HingeRules{}, j, i); break;
    }
  }
}

// The tree name of a kind ("hinge" for every hinge; a multi-body joint's parts
// as direction_first .. ball_third), as model files and settings texts write it.
inline const char* tree_name(JointKind kind) {
  switch (kind) {
    case JointKind::direction_first: return "direction_first";
    case JointKind::direction_second: return "direction_second";
    case JointKind::ball_first: return "ball_first";
    case JointKind::ball_second: return "ball_second";
    case JointKind::ball_third: return "ball_third";
    default: return "hinge";
  }
}

}  // namespace whip::joints
