// Motor noise on a movement (thesis §9.2; docs/studies.md): a normal draw of
// standard deviation `angles` [rad] added to every joint angle of the
// movement (the parameters named phi*) and then one of `durations` [s] added
// to every duration (those named D*), in the order of `names`, all from one
// stream. The motor-noise study and the robust objective share it, so a draw
// depends on its stream alone.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/sweep_sample.hpp"

namespace whip {

struct MotorNoise {
  double angles = 0.0;     // [rad]
  double durations = 0.0;  // [s]
};

// x perturbed in place; `names` are the movement's parameter names (x's size).
void add_motor_noise(Eigen::VectorXd& x, const std::vector<std::string>& names, const MotorNoise& noise,
                     KeyedRandom& stream);

}  // namespace whip
