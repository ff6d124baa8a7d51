// Direction-node chains beside their hinge2 twins, and the state of one
// expressed in the other's coordinates (tests of issue 15).
#pragma once
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "core/direction_node.hpp"
#include "dynamics/jacobian.hpp"
#include "dynamics/kinematics.hpp"

namespace whip::test {

inline Model spatial_chain(int n, double l, double m, double k, double b, double r, NodeJoint joint) {
  WhipSpec w = WhipSpec::uniform(n, l, m, k, b);
  w.spatial = true;
  w.node_radius = r;
  w.node_joint = joint;
  return build_model(w, ArmKind::none);
}

// The direction chain's (q, qd) with the same node positions and velocities as
// the hinge2 chain's (qh, qdh): each node's Q the smallest turn to its link
// direction d in its parent's frame (no twist), the rates from the node
// velocities by least squares on the node Jacobians (exact: the velocities are reachable).
inline void direction_state(const Model& hinge, const Eigen::VectorXd& qh, const Eigen::VectorXd& qdh,
                            const Model& direction, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const int n = hinge.summary.whip_nodes;
  Data dh(hinge);
  forward_kinematics(hinge, dh, qh);
  q.resize(direction.nq);
  Mat3 parent_rotation = Mat3::Identity();
  Vec3 previous = Vec3::Zero();
  Eigen::VectorXd node_velocity(3 * n);
  for (int k = 0; k < n; ++k) {
    const int body = hinge.summary.node_bodies[k];
    const Vec3 p = body_point(dh, body, hinge.inertia[body].com);
    const Vec3 world_d = (p - previous).normalized();
    previous = p;
    const Vec3 d = parent_rotation.transpose() * world_d;
    const int first = direction.summary.node_bodies[k] - 1;
    const Vec4 Q = direction_quaternion(d);
    q.segment<4>(direction.joint[first].iq) = Q;
    DirectionScratch ds;
    direction_calc(Q.data(), ds);
    parent_rotation = parent_rotation * ds.E.transpose();
    PointJacobian J;
    point_jacobian(hinge, dh, body, hinge.inertia[body].com, J);
    node_velocity.segment<3>(3 * k) = J * qdh;
  }
  Data dd(direction);
  forward_kinematics(direction, dd, q);
  Eigen::MatrixXd Jd(3 * n, direction.nv);
  for (int k = 0; k < n; ++k) {
    const int body = direction.summary.node_bodies[k];
    PointJacobian J;
    point_jacobian(direction, dd, body, direction.inertia[body].com, J);
    Jd.middleRows(3 * k, 3) = J;
  }
  qd = Jd.colPivHouseholderQr().solve(node_velocity);
}

}  // namespace whip::test
