// The exported model as MuJoCo 2.2 compiles it: structure, options, inertias
// (placeholder, then exact), and its kinematics against ours.
#include <catch2/catch.hpp>

#include <random>

#include "apps/mujoco/mj_whip.hpp"
#include "core/builders.hpp"
#include "core/presets.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;
using whip::test::fitted_model;
using whip::mujoco::MjWhip;

TEST_CASE("MuJoCo is 2.2 and compiles the spatial whip on the spatial arm", "[mujoco]") {
  REQUIRE(mujoco::version().rfind("2.2", 0) == 0);
  const Model model = fitted_model(ArmKind::spatial, true, 0.012);
  MjcfOptions o;
  o.timestep = 1e-4;
  o.target = Vec3(2.395, 0.0, 0.0);
  MjWhip mj(model, o);
  const mjModel* m = mj.m();
  REQUIRE(m->nv == 54);
  REQUIRE(m->nbody == 28);  // world, upper arm, forearm, 25 nodes
  REQUIRE(m->opt.integrator == mjINT_EULER);
  REQUIRE(m->opt.timestep == 1e-4);
  REQUIRE((m->opt.disableflags & mjDSBL_CONTACT) != 0);
  REQUIRE((m->opt.enableflags & mjENBL_ENERGY) != 0);
  REQUIRE(m->opt.gravity[2] == -9.81);
  for (int g = 0; g < m->ngeom; ++g) {
    REQUIRE(m->geom_contype[g] == 0);
    REQUIRE(m->geom_conaffinity[g] == 0);
  }
  for (int i = 0; i < model.nv; ++i) {
    REQUIRE(mj.dof(i) == i);  // a chain: MuJoCo's DOF order is ours
    REQUIRE(m->dof_armature[i] == 0.0);
    REQUIRE(m->dof_damping[i] == model.damping[i]);
    REQUIRE(m->jnt_stiffness[i] == model.stiffness[i]);
    REQUIRE(m->qpos_spring[i] == 0.0);
    REQUIRE(m->qpos0[i] == 0.0);
  }
  // Node 1's body: mass and sphere inertia as modelled, COM l below the joint.
  const int b = mj_name2id(m, mjOBJ_BODY, "node_1");
  const test::FittedNode node = test::fitted_node();
  const double r = default_spatial_node_radius;
  REQUIRE(m->body_mass[b] == node.m);
  REQUIRE(m->body_inertia[3 * b] == Approx(0.4 * node.m * r * r).epsilon(1e-15));
  REQUIRE(m->body_ipos[3 * b + 2] == -node.l);
}

TEST_CASE("point masses load with the placeholder, which the exact mode sets to 0", "[mujoco]") {
  const Model model = fitted_model(ArmKind::planar, false, 0.0);
  MjcfOptions o;
  MjWhip placeholder(model, o, false), exact(model, o, true);
  const int b = mj_name2id(exact.m(), mjOBJ_BODY, "node_7");
  REQUIRE(placeholder.m()->body_inertia[3 * b + 1] == mjcf_inertia_placeholder);
  REQUIRE(exact.m()->body_inertia[3 * b + 1] == 0.0);
  const int arm = mj_name2id(exact.m(), mjOBJ_BODY, "upper_arm");
  REQUIRE(exact.m()->body_inertia[3 * arm + 1] == 0.011937);
}

TEST_CASE("MuJoCo's tip site matches our kinematics at random configurations", "[mujoco]") {
  for (const Model& model : {fitted_model(ArmKind::planar, false, 0.0), fitted_model(ArmKind::spatial, true, 0.012)}) {
    MjWhip mj(model, MjcfOptions{});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(model.nv);
      for (int i = 0; i < model.nv; ++i) q[i] = u(rng);
      mj.set_state(q, Eigen::VectorXd::Zero(model.nv));
      mj_kinematics(mj.m(), mj.d());
      const Vec3 ours = point_position(model, q, model.tip_body, model.tip_offset);
      // Two independent products of ~30 rotations over 2.4 m: round-off ~1e-15 m.
      REQUIRE((mj.tip() - ours).norm() < 1e-13);
    }
  }
}
