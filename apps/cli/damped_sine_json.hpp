// JSON of an eq. 6.1 fit, shared by `whip spectrum --fit` and `whip decay-fit`.
#pragma once
#include <nlohmann/json.hpp>

#include "optimize/signal/damped_sine_fit.hpp"

namespace whip::cli {

// {"amplitude", "decay_time_s" (null when undamped), "frequency_hz", "phase"}
nlohmann::json damped_sine_json(const DampedSine& c);
// {"fit": {...}, "start": {...}, "rms_residual", "evaluations", "converged", "message"?}
nlohmann::json damped_sine_fit_json(const DampedSineFit& fit);
// A time that may be infinite (undamped): the number, or null.
nlohmann::json finite_or_null(double value);

}  // namespace whip::cli
