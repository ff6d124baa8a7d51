#include "dynamics/jacobian.hpp"

namespace whip {

void point_jacobian(const Model& model, const Data& data, int body, const Vec3& local, PointJacobian& J) {
  J.setZero(3, model.nv);
  const Vec3 point = body_point(data, body, local);
  for (int j = body; j >= 0; j = model.parent[j]) {
    const Vec3 axis_world = data.world_rotation[j] * motion_axis(model, data, j);
    J.col(j) = axis_world.cross(point - data.world_position[j]);
  }
}

std::vector<double> subtree_masses(const Model& model) {
  std::vector<double> m(static_cast<std::size_t>(model.nv));
  for (int i = 0; i < model.nv; ++i) m[i] = model.inertia[i].mass;
  for (int i = model.nv - 1; i >= 0; --i)
    if (model.parent[i] >= 0) m[model.parent[i]] += m[i];
  return m;
}

double total_mass(const Model& model) {
  double m = 0.0;
  for (const Inertia& I : model.inertia) m += I.mass;
  return m;
}

Vec3 center_of_mass(const Model& model, const Data& data) {
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < model.nv; ++i) sum += model.inertia[i].mass * body_point(data, i, model.inertia[i].com);
  return sum / total_mass(model);
}

}  // namespace whip
