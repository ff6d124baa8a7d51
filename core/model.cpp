#include "core/model.hpp"

#include <cmath>

#include "core/error.hpp"

namespace whip {
namespace {

bool is_planar_hinge(const ModelFields& m, int i) {
  const Vec3 planar_axis(0.0, -1.0, 0.0);
  const Inertia& I = m.inertia[i];
  return m.axis[i] == planar_axis && m.joint_origin[i].y() == 0.0 && I.com.y() == 0.0 &&
         I.inertia_com(0, 1) == 0.0 && I.inertia_com(1, 2) == 0.0;
}

// k when v = d e_k (d may be 0: then the lowest such k), else -1.
int on_axis(const Vec3& v) {
  for (int k = 0; k < 3; ++k)
    if (v[(k + 1) % 3] == 0.0 && v[(k + 2) % 3] == 0.0) return k;
  return -1;
}

Joint classify(const ModelFields& m, int i) {
  Joint j;
  j.iv = i;
  j.axis = m.axis[i];
  j.origin = m.joint_origin[i];
  j.origin_axis = on_axis(j.origin);
  j.massless = m.inertia[i].mass == 0.0 && m.inertia[i].inertia_com.isZero();
  j.sprung = m.stiffness.size() > i && m.stiffness[i] != 0.0;
  if (m.joint_type[i] == JointKind::direction_first) {
    j.kind = JointKind::direction_first;
    j.nq = 4;
    return j;
  }
  if (m.joint_type[i] == JointKind::direction_second) {
    j.kind = JointKind::direction_second;
    j.nq = 0;
    return j;
  }
  if (m.joint_type[i] == JointKind::ball_first || m.joint_type[i] == JointKind::ball_second ||
      m.joint_type[i] == JointKind::ball_third) {
    j.kind = m.joint_type[i] == JointKind::ball_first    ? JointKind::ball_first
             : m.joint_type[i] == JointKind::ball_second ? JointKind::ball_second
                                                          : JointKind::ball_third;
    j.nq = j.kind == JointKind::ball_first ? 4 : 0;
    return j;
  }
  int k = -1;
  for (int a = 0; a < 3; ++a)
    if (std::abs(j.axis[a]) == 1.0 && j.axis.squaredNorm() == 1.0) k = a;
  const bool at_origin = j.origin.isZero();
  const int t = at_origin ? -1 : j.origin_axis;
  if (k < 0 || (!at_origin && t < 0)) return j;  // general hinge
  j.kind = axis_hinge(k, t);
  j.sign = j.axis[k];
  j.offset = t >= 0 ? j.origin[t] : 0.0;
  return j;
}

}  // namespace

void derive_constants(ModelFields& m) {
  m.joint_type.resize(static_cast<std::size_t>(m.nv), JointKind::hinge);
  m.nq = 0;
  m.joint.clear();
  m.body_matrix.clear();
  m.body_sym.clear();
  m.general_joints = 0;
  m.direction_nodes = 0;
  m.ball_joints = 0;
  for (int i = 0; i < m.nv; ++i) {
    Joint j = classify(m, i);
    j.iq = m.nq;
    if (j.kind == JointKind::general_hinge) j.slot = m.general_joints++;
    if (j.kind == JointKind::direction_first) j.slot = m.direction_nodes++;
    if (j.kind == JointKind::direction_second) {  // shares its first part's d and scratch
      if (m.parent[i] != i - 1 || m.joint_type[static_cast<std::size_t>(m.parent[i])] != JointKind::direction_first)
        throw InputError(m.joint_names[i] + ": a direction node's second part must directly follow its first part");
      j.iq = m.joint[static_cast<std::size_t>(m.parent[i])].iq;
      j.slot = m.joint[static_cast<std::size_t>(m.parent[i])].slot;
    }
    if (j.kind == JointKind::ball_first) j.slot = m.ball_joints++;
    if (j.kind == JointKind::ball_second || j.kind == JointKind::ball_third) {  // the first part's Q and scratch
      const JointKind before = j.kind == JointKind::ball_second ? JointKind::ball_first : JointKind::ball_second;
      if (m.parent[i] != i - 1 || m.joint_type[static_cast<std::size_t>(m.parent[i])] != before)
        throw InputError(m.joint_names[i] + ": a ball joint's parts must follow one another");
      j.iq = m.joint[static_cast<std::size_t>(m.parent[i])].iq;
      j.slot = m.joint[static_cast<std::size_t>(m.parent[i])].slot;
    }
    if (j.kind >= JointKind::ball_first && j.sprung)  // eq. 8.1 acts through the controller, not a spring
      throw InputError(m.joint_names[i] + ": a ball joint has no spring (k = 0 expected)");
    m.nq += j.nq;
    m.joint.push_back(j);
    m.body_matrix.push_back(m.inertia[i].matrix());
    m.body_sym.push_back(SymInertia6::from(m.body_matrix.back()));
  }
  m.axis_aligned = m.general_joints == 0 && m.direction_nodes == 0 && m.ball_joints == 0;

  m.planar = m.nv > 0 && m.gravity.y() == 0.0 && m.direction_nodes == 0 && m.ball_joints == 0;
  for (int i = 0; i < m.nv; ++i) m.planar = m.planar && is_planar_hinge(m, i);
  m.planar_model = PlanarModel{};
  if (!m.planar) return;
  PlanarModel& p = m.planar_model;
  for (int i = 0; i < m.nv; ++i) {
    const Inertia& I = m.inertia[i];
    p.placement.emplace_back(m.joint_origin[i].x(), m.joint_origin[i].z());
    p.body_matrix.push_back(planar::inertia_matrix(I.mass, Eigen::Vector2d(I.com.x(), I.com.z()), I.inertia_com(1, 1)));
    p.body_sym.push_back(planar::Sym3::from(p.body_matrix.back()));
  }
  p.gravity = Eigen::Vector2d(m.gravity.x(), m.gravity.z());
}

}  // namespace whip
