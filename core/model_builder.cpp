#include "core/model_builder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/planar.hpp"

namespace whip {
namespace {

void require_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(fmt::format("{} = {} is not finite: expected a finite number", what, x));
}

void require_non_negative(double x, const std::string& what) {
  require_finite(x, what);
  if (x < 0.0) throw InputError(fmt::format("{} = {} is negative: expected >= 0", what, x));
}

bool is_planar_hinge(const Model& m, int i) {
  const Vec3 planar_axis(0.0, -1.0, 0.0);
  const Inertia& I = m.inertia[i];
  return m.axis[i] == planar_axis && m.joint_origin[i].y() == 0.0 &&
         I.com.y() == 0.0 && I.inertia_com(0, 1) == 0.0 && I.inertia_com(1, 2) == 0.0;
}

void fill_planar(Model& m) {
  m.planar = true;
  for (int i = 0; i < m.nv; ++i) m.planar = m.planar && is_planar_hinge(m, i);
  m.planar = m.planar && m.gravity.y() == 0.0;
  if (!m.planar) return;
  PlanarModel& p = m.planar_model;
  for (int i = 0; i < m.nv; ++i) {
    p.placement.emplace_back(m.joint_origin[i].x(), m.joint_origin[i].z());
    p.com.emplace_back(m.inertia[i].com.x(), m.inertia[i].com.z());
    p.mass.push_back(m.inertia[i].mass);
    p.inertia_com.push_back(m.inertia[i].inertia_com(1, 1));
    p.body_matrix.push_back(planar::inertia_matrix(p.mass.back(), p.com.back(), p.inertia_com.back()));
    p.body_sym.push_back(planar::Sym3::from(p.body_matrix.back()));
  }
  p.gravity = Eigen::Vector2d(m.gravity.x(), m.gravity.z());
}

void fill_axis_aligned(Model& m) {
  m.axis_aligned = true;
  for (int i = 0; i < m.nv; ++i) {
    const int k = m.axis_index[i];
    const bool at_origin = m.joint_origin[i].isZero();
    const int t = at_origin ? -1 : m.origin_axis[i];
    if (k < 0 || (!at_origin && t < 0)) m.axis_aligned = false;
    AxisJoint j;
    j.kernel = 4 * std::max(k, 0) + (t + 1);
    j.sign = k >= 0 ? m.axis[i][k] : 1.0;
    j.offset = t >= 0 ? m.joint_origin[i][t] : 0.0;
    j.massless = m.body_matrix[i].isZero();
    m.axis_joint.push_back(j);
    m.body_sym.push_back(SymInertia6::from(m.body_matrix[i]));
  }
  if (!m.axis_aligned) {
    m.axis_joint.clear();
    m.body_sym.clear();
  }
}

}  // namespace

int ModelBuilder::add_hinge(const HingeSpec& spec) {
  const std::string who = spec.name.empty() ? fmt::format("joint {}", model_.nv) : spec.name;
  if (spec.parent < -1 || spec.parent >= model_.nv)
    throw InputError(fmt::format("{}: parent {} does not exist: expected -1 or an index below {}", who, spec.parent, model_.nv));
  const double norm = spec.axis.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-12)
    throw InputError(fmt::format("{}: axis ({}, {}, {}) has norm {}: expected a unit vector", who, spec.axis.x(),
                                 spec.axis.y(), spec.axis.z(), norm));
  for (int k = 0; k < 3; ++k) require_finite(spec.origin[k], who + " origin");
  require_non_negative(spec.body.mass, who + " body mass");
  require_non_negative(spec.stiffness, who + " stiffness");
  require_non_negative(spec.damping, who + " damping");
  require_finite(spec.pivot_scale, who + " pivot scale");
  if (spec.pivot_scale <= 0.0) throw InputError(fmt::format("{}: pivot scale {} must be > 0", who, spec.pivot_scale));

  model_.parent.push_back(spec.parent);
  model_.joint_origin.push_back(spec.origin);
  model_.axis.push_back(spec.axis);
  int axis_index = -1;
  for (int k = 0; k < 3; ++k)
    if (std::abs(spec.axis[k]) == 1.0 && spec.axis.squaredNorm() == 1.0) axis_index = k;
  model_.axis_index.push_back(axis_index);
  int origin_axis = -1;
  for (int k = 0; k < 3; ++k)
    if (spec.origin[(k + 1) % 3] == 0.0 && spec.origin[(k + 2) % 3] == 0.0) origin_axis = k;
  model_.origin_axis.push_back(origin_axis);
  model_.inertia.push_back(spec.body);
  model_.body_matrix.push_back(spec.body.matrix());
  model_.pivot_scale.push_back(spec.pivot_scale);
  model_.joint_names.push_back(who);
  const int n = model_.nv + 1;
  model_.stiffness.conservativeResize(n);
  model_.damping.conservativeResize(n);
  model_.stiffness[n - 1] = spec.stiffness;
  model_.damping[n - 1] = spec.damping;
  model_.nv = n;
  return n - 1;
}

void ModelBuilder::set_tip(int body, const Vec3& offset) {
  model_.tip_body = body;
  model_.tip_offset = offset;
}

Model ModelBuilder::build() const {
  if (model_.nv < 1) throw InputError("model has no joints: expected at least one");
  Model m = model_;
  if (m.tip_body < 0) {
    m.tip_body = m.nv - 1;
    m.tip_offset = m.inertia.back().com;
  }
  fill_planar(m);
  fill_axis_aligned(m);
  return m;
}

}  // namespace whip
