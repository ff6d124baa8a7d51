// The one serialisation of the signal analysis's and the identification's
// results (issue 32): a mode's frequency and decay time, eq. 6.1's damped sine
// and its fit, a spectral peak, a linear mode, the k, b fit. The CLI's --json
// (spectrum, decay-fit, modes, fit) and the Python module build on these.
#pragma once
#include <nlohmann/json.hpp>

#include "dynamics/linearization.hpp"
#include "optimize/signal/damped_sine_fit.hpp"
#include "optimize/signal/modal_fit.hpp"
#include "optimize/signal/spectrum.hpp"

namespace whip {

// A time that may be infinite (undamped): the number, or null.
nlohmann::json finite_or_null(double value);
// {"frequency_hz", "decay_time_s" (null when undamped)}: what every mode and fit reports.
nlohmann::json mode_json(double frequency_hz, double decay_time_s);

// Eq. 6.1: mode_json and amplitude, phase.
nlohmann::json to_json(const DampedSine& c);
// {"fit": {...}, "start": {...}, "rms_residual", "evaluations", "converged", "message"?}
nlohmann::json to_json(const DampedSineFit& fit);
// {"frequency_hz" (refined), "bin_frequency_hz" (raw), "amplitude" (refined magnitude)}
nlohmann::json to_json(const SpectralPeak& p);
// mode_json and damping_ratio, eigenvalue [re, im], shape.
nlohmann::json to_json(const Mode& m);
// converged, feasible, zero_stiffness_frequency_hz; with a solution stiffness,
// damping, mode_json, start, evaluations; without, those null and the message.
nlohmann::json to_json(const ModalFitResult& r);

}  // namespace whip
