// Spectral analysis (thesis section 5.2.2, figure 5-2): the FFT peak refinement
// on synthetic sinusoids of known frequency, and acceptance 7: the pivot-excited
// chain (3, 0.1, 0.02, 0.05, 0.001) oscillates at its lowest linear mode.
#include <cmath>

#include <catch2/catch.hpp>
#include <Eigen/Core>

#include "core/constants.hpp"
#include "optimize/signal/spectrum.hpp"
#include "apps/studies/spectrum_experiment.hpp"
#include "core/error.hpp"

using namespace whip;

namespace {

constexpr double kRate = 500.0;  // Hz, the thesis's sampling

// a sin(2 pi f t + phase) + b sin(2 pi g t) at kRate, n samples from t = 0.
Eigen::VectorXd two_tones(Eigen::Index n, double a, double f, double phase, double b, double g) {
  Eigen::VectorXd x(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = j / kRate;
    x[j] = a * std::sin(2 * pi * f * t + phase) + b * std::sin(2 * pi * g * t) + 0.01;  // + an offset
  }
  return x;
}

ModelConfig thesis_chain(double b) {
  ModelConfig c;
  c.whip = WhipSpec::uniform(3, 0.1, 0.02, 0.05, b);
  c.description = "(3, 0.1, 0.02, 0.05, b)";
  return c;
}

}  // namespace

TEST_CASE("Parabolic vertex of three samples of a parabola", "[spectrum]") {
  // y = 2 - 3 (x - 0.3)^2 at x = -1, 0, 1: the vertex is at 0.3 exactly.
  const auto y = [](double x) { return 2.0 - 3.0 * (x - 0.3) * (x - 0.3); };
  REQUIRE(parabolic_vertex_offset(y(-1), y(0), y(1)) == Approx(0.3).margin(1e-15));
  REQUIRE(parabolic_vertex_offset(1.0, 1.0, 1.0) == 0.0);  // flat: no refinement
}

TEST_CASE("Refined FFT peak of a sinusoid between bins", "[spectrum]") {
  // 40 s at 500 Hz: raw bins of 0.025 Hz. f = 1.16840 Hz (the chain's lowest
  // mode) is bin 46.736, so the raw estimate is bin 47 = 1.175 Hz, the thesis's value.
  const double f = 1.16840;
  const Eigen::VectorXd x = two_tones(20000, 0.3, f, 0.4, 0.05, 4.28104);
  const Spectrum raw = amplitude_spectrum(x, kRate, Window::rectangular);
  REQUIRE(raw.bin_hz() == Approx(0.025).epsilon(1e-14));
  const auto r = find_peak(raw, 0.05, 250.0);
  REQUIRE(r);
  CHECK(r->bin == 47);
  CHECK(r->bin_frequency_hz == Approx(1.175).epsilon(1e-14));

  // Padded to 2^20 (bins of 4.8e-4 Hz) the Hann main lobe (half-width 2 raw
  // bins) spans ~210 padded bins; over 3 of them its log is a parabola up to
  // O(h^3) terms, so the vertex lands within ~1e-5 of a padded bin (5e-9 Hz;
  // measured 7e-10 Hz). The 4.28 Hz tone's Hann sidelobe, 124 raw bins away,
  // is ~1e-7 of the peak and shifts it by less.
  const Spectrum padded = amplitude_spectrum(x, kRate, Window::hann, 1 << 20);
  const auto p = find_peak(padded, 0.05, 250.0);
  REQUIRE(p);
  CAPTURE(p->frequency_hz - f);
  CHECK(std::abs(p->frequency_hz - f) < 1e-8);
  CHECK(p->magnitude == Approx(0.3).epsilon(1e-4));  // the amplitude scaling: 2 |X| / sum(w)

  // Unpadded, the same parabola through three 0.025 Hz Hann bins: there the
  // lobe is far from a Gaussian and the vertex is biased by up to a few % of a
  // bin (measured -3.9e-4 Hz = 1.6 % here), still 17x better than the raw bin's 6.6e-3 Hz.
  const Spectrum coarse = amplitude_spectrum(x, kRate, Window::hann);
  const auto c = find_peak(coarse, 0.05, 250.0);
  REQUIRE(c);
  CAPTURE(c->frequency_hz - f);
  CHECK(std::abs(c->frequency_hz - f) < 0.03 * 0.025);
}

TEST_CASE("Spectrum input validation", "[spectrum][validation]") {
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(100);
  REQUIRE_THROWS_AS(amplitude_spectrum(x, kRate, Window::hann, 50), InputError);
  REQUIRE_THROWS_AS(amplitude_spectrum(x, 0.0, Window::hann), InputError);
  REQUIRE_THROWS_AS(amplitude_spectrum(Eigen::VectorXd::Ones(3), kRate, Window::hann), InputError);
  Eigen::VectorXd bad = x;
  bad[7] = std::nan("");
  REQUIRE_THROWS_AS(amplitude_spectrum(bad, kRate, Window::hann), InputError);

  SpectrumExperimentOptions o;
  REQUIRE_NOTHROW(o.validate());
  o.segment_end = 301.0;  // outside the 300 s record
  REQUIRE_THROWS_AS(o.validate(), InputError);
  o = {};
  o.segment_start = 60.0;  // empty segment
  REQUIRE_THROWS_AS(o.validate(), InputError);
  o = {};
  o.padded_length = 1000;  // shorter than the 20000-sample segment
  REQUIRE_THROWS_AS(o.validate(), InputError);
  o = {};
  o.sample_rate = -500.0;
  REQUIRE_THROWS_AS(o.validate(), InputError);

  IntegratorOptions io;
  io.dt = 3e-4;  // does not divide the 2 ms sample period
  SpectrumExperimentOptions shortrun;
  shortrun.duration = 1.0;
  shortrun.segment_start = 0.0;
  shortrun.segment_end = 1.0;
  REQUIRE_THROWS_AS(run_spectrum_experiment(thesis_chain(0.001), io, shortrun), InputError);
  ModelConfig arm = thesis_chain(0.001);
  arm.arm = ArmKind::planar;
  REQUIRE_THROWS_AS(run_spectrum_experiment(arm, IntegratorOptions{}, shortrun), InputError);
}

TEST_CASE("Acceptance 7: the excited chain oscillates at its lowest mode", "[spectrum][acceptance]") {
  // Section 5.2.2 with a record cut to 60 s (the analysed 20 s .. 60 s segment
  // is the same as in the 300 s record: the run is causal). Linear theory:
  // 1.168230 Hz at b = 0.001 (the higher modes have tau = 0.21 s and 0.04 s,
  // gone by 20 s).
  SpectrumExperimentOptions o;
  o.duration = 60.0;
  IntegratorOptions rk4;
  rk4.kind = IntegratorKind::rk4;
  rk4.dt = 1e-3;  // omega_3 h = 0.056: RK4's phase error (omega h)^4 / 120 ~ 1e-7
  IntegratorOptions cvode;
  cvode.kind = IntegratorKind::cvode;
  cvode.rtol = 1e-9;
  cvode.atol = 1e-11;
  for (const IntegratorOptions& io : {rk4, cvode}) {
    const SpectrumExperimentResult r = run_spectrum_experiment(thesis_chain(0.001), io, o);
    REQUIRE(r.theory_hz.size() == 3);
    CHECK(r.theory_hz[0] == Approx(1.168230).margin(1e-6));
    REQUIRE(r.analysis.dominant);
    const double f = r.analysis.dominant->frequency_hz;
    CAPTURE(to_string(io.kind), f, f - r.theory_hz[0]);
    CHECK(std::abs(f - 1.1682) < 0.002);  // acceptance 7
    // Much tighter in fact: measured +4.3e-8 Hz (RK4) and +5.0e-8 Hz (CVODE),
    // the estimator's bias on a decaying line; the amplitude is 5e-5 rad, so
    // the pendulum's nonlinear shift ~ theta^2 / 16 is ~1e-10.
    CHECK(std::abs(f - r.theory_hz[0]) < 1e-6);
    // The raw 0.025 Hz bin is the thesis's 1.175 Hz = 47 x 0.025.
    REQUIRE(r.analysis.raw);
    CHECK(r.analysis.raw->bin == 47);
    // The dominant peak is the first mode's.
    REQUIRE(r.analysis.mode_peaks[0].peak);
    CHECK(r.analysis.mode_peaks[0].peak->frequency_hz == f);
  }
}
