// Energies: kinetic 1/2 qd^T M qd, gravity sum m g z (z from the origin),
// spring 1/2 sum k q^2 (a direction node: 1/2 k theta^2, core/direction_node.hpp).
#pragma once
#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

struct Energy {
  double kinetic = 0.0;
  double gravity = 0.0;
  double spring = 0.0;
  double total() const { return kinetic + gravity + spring; }
};

// Runs forward_kinematics and a velocity pass. base_velocity is the pivot's
// linear velocity in the world: the kinetic energy is measured in the inertial frame.
Energy energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
              const Vec3& base_velocity = Vec3::Zero());
double spring_energy(const Model& model, const VectorRef& q);

}  // namespace whip
