#include "apps/cli/damped_sine_json.hpp"

#include <cmath>

namespace whip::cli {

nlohmann::json finite_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json damped_sine_json(const DampedSine& c) {
  return {{"amplitude", c.amplitude},
          {"decay_time_s", finite_or_null(c.decay_time())},
          {"frequency_hz", c.frequency_hz},
          {"phase", c.phase}};
}

nlohmann::json damped_sine_fit_json(const DampedSineFit& f) {
  nlohmann::json j = {{"fit", damped_sine_json(f.fit)},
                      {"start", damped_sine_json(f.start)},
                      {"rms_residual", f.rms_residual},
                      {"evaluations", f.evaluations},
                      {"converged", f.converged}};
  if (!f.message.empty()) j["message"] = f.message;
  return j;
}

}  // namespace whip::cli
