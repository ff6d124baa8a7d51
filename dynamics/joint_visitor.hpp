// The visitor that hands each spatial joint's traits object to a pass: a
// switch over the closed set of kinds (core/model.hpp, JointKind), so no call
// is virtual.
#pragma once
#include "dynamics/ball_traits.hpp"
#include "dynamics/direction_traits.hpp"
#include "dynamics/joint_traits.hpp"

namespace whip::joints {

// Calls f with the traits object of a spatial joint. c, s: the joint's rotation
// scratch; E: a general hinge's rotation; dir: a direction node's geometry;
// ball: a ball joint's (each read only for its kind, may be null otherwise).
template <class F>
WHIP_INLINE void visit_spatial(const Joint& j, double& c, double& s, Mat3* E, DirectionScratch* dir, BallScratch* ball,
                               F&& f) {
  switch (j.kind) {
#define WHIP_AXIS_CASE(K, T)         \
  case axis_hinge(K, T): { \
    AxisHinge<K, T> J{j, c, s};        \
    f(J);                              \
    return;                            \
  }
    WHIP_AXIS_CASE(0, -1) WHIP_AXIS_CASE(0, 0) WHIP_AXIS_CASE(0, 1) WHIP_AXIS_CASE(0, 2)
    WHIP_AXIS_CASE(1, -1) WHIP_AXIS_CASE(1, 0) WHIP_AXIS_CASE(1, 1) WHIP_AXIS_CASE(1, 2)
    WHIP_AXIS_CASE(2, -1) WHIP_AXIS_CASE(2, 0) WHIP_AXIS_CASE(2, 1) WHIP_AXIS_CASE(2, 2)
#undef WHIP_AXIS_CASE
    case JointKind::direction_first: {
      DirectionFirst J{{j, dir->E}, *dir};
      f(J);
      return;
    }
    case JointKind::direction_second: {
      DirectionSecond J{{}, *dir};
      f(J);
      return;
    }
    case JointKind::ball_first: {
      BallFirst J{{j, ball->E}, *ball};
      f(J);
      return;
    }
    case JointKind::ball_second: {
      BallSecond J{{}, *ball};
      f(J);
      return;
    }
    case JointKind::ball_third: {
      BallThird J{{}, *ball};
      f(J);
      return;
    }
    default: {
      GeneralHinge J{{j, *E}};
      f(J);
      return;
    }
  }
}

}  // namespace whip::joints
