// Eq. 6.1 fits (thesis section 6.1, figure 6-5): Nelder-Mead recovers a known
// damped sinusoid, and acceptance 8: the released fitted whip's tip decays at
// its lowest linear mode's frequency and decay time.
#include <cmath>

#include <catch2/catch.hpp>
#include <Eigen/Core>

#include "core/constants.hpp"
#include "optimize/signal/damped_sine_fit.hpp"
#include "apps/studies/decay_experiment.hpp"
#include "optimize/signal/spectrum.hpp"
#include "core/error.hpp"

using namespace whip;

TEST_CASE("Nelder-Mead recovers all four parameters of eq. 6.1", "[decay-fit]") {
  // Figure 6-5's curve (C, tau, f, phi) = (0.18019 m, 29.07 s, 0.45 Hz, -1.27),
  // 20 s at 500 Hz, plus a fast decaying 1.8 Hz transient as the whip's higher modes.
  const DampedSine truth{0.18019, 1.0 / 29.07, 0.45, -1.27};
  const Eigen::Index n = 10001;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 20.0);
  Eigen::VectorXd x(n), xt(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    x[j] = truth(t[j]);
    xt[j] = x[j] + 0.02 * std::exp(-t[j] / 0.157) * std::sin(2 * pi * 1.79 * t[j]);
  }
  const Spectrum s = amplitude_spectrum(x, 500.0, Window::hann, 1 << 18);
  const auto peak = find_peak(s, 0.1, 250.0);
  REQUIRE(peak);
  // Exact data: the start is off (FFT peak 0.449994 Hz, quarter-RMS tau 31.5 s);
  // the fit recovers the truth to its xtol_rel of 1e-10 (measured: all four to 1e-9).
  const DampedSineFit fit = fit_damped_sine(t, x, damped_sine_start(t, x, peak->frequency_hz));
  CAPTURE(fit.evaluations, fit.fit.frequency_hz, fit.fit.decay_time(), fit.fit.amplitude, fit.fit.phase);
  REQUIRE(fit.converged);
  CHECK(fit.fit.frequency_hz == Approx(truth.frequency_hz).epsilon(1e-7));
  CHECK(fit.fit.decay_time() == Approx(29.07).epsilon(1e-6));
  CHECK(fit.fit.amplitude == Approx(truth.amplitude).epsilon(1e-7));
  CHECK(fit.fit.phase == Approx(truth.phase).epsilon(1e-7));
  CHECK(fit.rms_residual < 1e-8);

  // The transient moves the least-squares optimum of the single-mode model
  // (measured: tau +0.9 %, f -2.7e-5 Hz), the same kind of shift the whip's own
  // higher modes cause below, and well inside acceptance 8's 3 % and 0.005 Hz.
  const DampedSineFit ft = fit_damped_sine(t, xt, damped_sine_start(t, xt, peak->frequency_hz));
  REQUIRE(ft.converged);
  CHECK(ft.fit.frequency_hz == Approx(0.45).margin(1e-4));
  CHECK(ft.fit.decay_time() == Approx(29.07).epsilon(0.015));
}

TEST_CASE("Damped-sine fit and decay options reject bad input", "[decay-fit][validation]") {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(100, 0.0, 1.0);
  REQUIRE_THROWS_AS(fit_damped_sine(t, Eigen::VectorXd::Zero(99), DampedSine{}), InputError);
  REQUIRE_THROWS_AS(fit_damped_sine(t.head(5), t.head(5), DampedSine{}), InputError);
  REQUIRE(release_angle_for_tip_offset(0.2, 1.8) == Approx(0.1113).margin(5e-5));  // asin(0.2 / 1.8)
  REQUIRE_THROWS_AS(release_angle_for_tip_offset(1.8, 1.8), InputError);
  REQUIRE_THROWS_AS(release_angle_for_tip_offset(0.0, 1.8), InputError);
  DecayExperimentOptions o;
  REQUIRE_THROWS_AS(o.validate(), InputError);  // angle 0: nothing to decay
  o.angle = 0.1;
  REQUIRE_NOTHROW(o.validate());
  o.padded_length = 100;  // shorter than the record
  REQUIRE_THROWS_AS(o.validate(), InputError);
}

TEST_CASE("Acceptance 8: decay-fit of the released fitted whip", "[decay-fit][acceptance]") {
  // Table 6.1's whip, the tip 0.2 m out, 20 s at 500 Hz, semi-implicit Euler
  // h = 1e-4 (the command's default, MuJoCo's scheme). Linear prediction
  // (whip modes --whip fitted): 0.450012 Hz, tau = 29.168 s.
  DecayExperimentOptions o;
  o.angle = release_angle_for_tip_offset(0.2, 1.8);
  const DecayExperimentResult r = run_decay_experiment(preset("fitted"), IntegratorOptions{}, o);
  CHECK(r.linear_frequency_hz == Approx(0.450012).margin(1e-6));
  CHECK(r.linear_decay_time_s == Approx(29.168).margin(0.01));
  REQUIRE(r.fit.converged);
  const double f = r.fit.fit.frequency_hz, tau = r.fit.fit.decay_time();
  CAPTURE(f, tau, r.fit.fit.amplitude, r.fit.fit.phase, r.fit.rms_residual, r.fft_peak_hz);
  CHECK(std::abs(f - 0.450) <= 0.005);                           // acceptance 8
  CHECK(std::abs(tau / r.linear_decay_time_s - 1.0) <= 0.03);    // acceptance 8
}
