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

// The energies of the state whose velocity stage Data holds (the pivot at rest;
// q is that state's configuration, for the springs). Throws InputError unless
// data.holds(Stage::velocity, state) (dynamics/kinematics.hpp: require_stage).
Energy stage_energy(const Model& model, const Data& data, const VectorRef& q, std::uint64_t state);
// Linear momentum sum m_i v_com,i in the world, from the velocity stage of `state`.
Vec3 stage_linear_momentum(const Model& model, const Data& data, std::uint64_t state);

// Runs forward_kinematics and a velocity pass. base_velocity is the pivot's
// linear velocity in the world: the kinetic energy is measured in the inertial frame.
Energy energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
              const Vec3& base_velocity = Vec3::Zero());
double spring_energy(const Model& model, const VectorRef& q);

}  // namespace whip
