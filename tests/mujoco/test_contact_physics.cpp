// Issue 39, physics checks against MuJoCo 2.2.2: the tip sphere of the
// authors' N10 file (capsule links) swung head-on into the target sphere.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <mujoco/mujoco.h>

#include "contact_fixture.hpp"
#include "dynamics/kinematics.hpp"

using namespace whip;

namespace {

struct Impact {
  double depth = 0.0;               // deepest penetration of the tip into the target
  double v_in = 0.0, v_out = 0.0;   // the tip's speed along the line of centres, first contact and separation
  int steps = 0;                    // steps in contact
};

// The tip-target distance minus the radii and the tip's velocity along the line of centres, per state.
void track(Impact& im, bool& touching, double gap, double v_normal) {
  if (gap < 0.0) {
    if (!touching) im.v_in = v_normal;
    touching = true;
    ++im.steps;
    im.depth = std::max(im.depth, -gap);
  } else if (touching && im.v_out == 0.0) {
    im.v_out = v_normal;
  }
}

}  // namespace

TEST_CASE("the tip sphere hitting the target head-on: MuJoCo's penetration and rebound", "[mujoco][contact]") {
  test::CapsuleFile f("1_2D_model_w_N10.xml");
  const Vec3 target = *f.import.config.target;
  const int tip = f.model.tip_body;
  const double h = 1e-4, radii = 0.02 + 0.03;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(f.model.nv), qd0 = Eigen::VectorXd::Zero(f.model.nv);
  q0[0] = M_PI / 2 - 0.25;  // the straight arm and whip below the target, swung up at 4 rad/s
  qd0[0] = 4.0;
  Inputs inputs;
  inputs.contacts = f.contacts;
  IntegratorOptions io;
  auto ours = make_integrator(f.model, inputs, io);
  ours->reset(0.0, q0, qd0);
  mujoco::MjWhip mj(f.file, true);
  mj.set_state(q0, qd0);
  Impact a, b;
  bool touch_a = false, touch_b = false;
  Data data(f.model);
  PointJacobian J(3, f.model.nv);
  for (long k = 0; k < 2500; ++k) {
    // Ours at state k.
    forward_kinematics(f.model, data, ours->q());
    const Vec3 p = tip_position(f.model, data);
    point_jacobian(f.model, data, tip, f.model.tip_offset, J);
    const Vec3 n = (target - p).normalized();
    track(a, touch_a, (target - p).norm() - radii, n.dot(J * ours->qd()));
    // MuJoCo at state k (mj_step's kinematics are those of the state before it steps).
    Eigen::VectorXd q, qd;
    mj.get_state(q, qd);
    forward_kinematics(f.model, data, q);
    const Vec3 pm = tip_position(f.model, data);
    point_jacobian(f.model, data, tip, f.model.tip_offset, J);
    const Vec3 nm = (target - pm).normalized();
    track(b, touch_b, (target - pm).norm() - radii, nm.dot(J * qd));
    REQUIRE(ours->advance_to((k + 1) * h).ok());
    mj_step(mj.m(), mj.d());
  }
  std::printf("head-on impact: depth ours %.9e MuJoCo %.9e m, %d/%d steps in contact, "
              "v_in %.6f/%.6f, v_out %.6f/%.6f m/s\n", a.depth, b.depth, a.steps, b.steps, a.v_in, b.v_in, a.v_out, b.v_out);
  REQUIRE(b.steps > 0);
  REQUIRE(a.v_out != 0.0);
  REQUIRE(a.v_in > 0.0);         // approaching
  REQUIRE(a.v_out < 0.0);        // rebounding
  REQUIRE(-a.v_out < a.v_in);    // the soft constraint's damping takes energy
  REQUIRE(a.steps == b.steps);
  REQUIRE(std::abs(a.depth - b.depth) <= 1e-9);
  REQUIRE(std::abs(a.v_in - b.v_in) <= 1e-9);
  REQUIRE(std::abs(a.v_out - b.v_out) <= 1e-8);
}
