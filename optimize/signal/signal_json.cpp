#include "optimize/signal/signal_json.hpp"

#include <cmath>
#include <vector>

namespace whip {

using nlohmann::json;

json finite_or_null(double value) { return std::isfinite(value) ? json(value) : json(); }

json mode_json(double frequency_hz, double decay_time_s) {
  return {{"frequency_hz", frequency_hz}, {"decay_time_s", finite_or_null(decay_time_s)}};
}

json to_json(const DampedSine& c) {
  json j = mode_json(c.frequency_hz, c.decay_time());
  j.update({{"amplitude", c.amplitude}, {"phase", c.phase}});
  return j;
}

json to_json(const DampedSineFit& f) {
  json j = {{"fit", to_json(f.fit)},
            {"start", to_json(f.start)},
            {"rms_residual", f.rms_residual},
            {"evaluations", f.evaluations},
            {"converged", f.converged}};
  if (!f.message.empty()) j["message"] = f.message;
  return j;
}

json to_json(const SpectralPeak& p) {
  return {{"frequency_hz", p.frequency_hz}, {"bin_frequency_hz", p.bin_frequency_hz}, {"amplitude", p.magnitude}};
}

json to_json(const Mode& m) {
  json j = mode_json(m.frequency_hz, m.decay_time_s);
  j.update({{"damping_ratio", m.damping_ratio},
            {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
            {"shape", std::vector<double>(m.shape.data(), m.shape.data() + m.shape.size())}});
  return j;
}

json to_json(const ModalFitResult& r) {
  json j = {{"converged", r.converged},
            {"feasible", r.feasible},
            {"zero_stiffness_frequency_hz", r.zero_stiffness_frequency_hz}};
  if (r.converged) {
    j.update(mode_json(r.frequency_hz, r.decay_time_s));
    j.update({{"stiffness", r.stiffness},
              {"damping", r.damping},
              {"start", {{"stiffness", r.start_stiffness}, {"damping", r.start_damping}}},
              {"evaluations", r.evaluations}});
  } else {  // never a negative or NaN parameter: no values when there is no solution
    json mode = mode_json(0.0, 0.0);
    for (json& value : mode) value = nullptr;
    j.update(mode);
    j.update({{"stiffness", nullptr}, {"damping", nullptr}, {"message", r.message}});
  }
  return j;
}

}  // namespace whip
