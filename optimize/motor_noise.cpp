#include "optimize/motor_noise.hpp"

#include "core/error.hpp"

namespace whip {

void add_motor_noise(Eigen::VectorXd& x, const std::vector<std::string>& names, const MotorNoise& noise,
                     KeyedRandom& stream) {
  if (static_cast<std::size_t>(x.size()) != names.size())
    throw InputError("motor noise: expected one parameter name per movement parameter");
  if (noise.angles <= 0.0 && noise.durations <= 0.0) return;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind("phi", 0) == 0) x[static_cast<Eigen::Index>(i)] += noise.angles * stream.normal();
  if (noise.durations > 0.0)
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].rfind("D", 0) == 0) x[static_cast<Eigen::Index>(i)] += noise.durations * stream.normal();
}

}  // namespace whip
