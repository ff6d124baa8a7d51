#include "optimize/signal/spectrum.hpp"

#include "core/checked_number.hpp"
#include "core/constants.hpp"

#include <cmath>
#include <complex>
#include <vector>

#include <fmt/format.h>
#include <unsupported/Eigen/FFT>

#include "core/error.hpp"

namespace whip {
namespace {
}

Eigen::VectorXd window_weights(Window window, Eigen::Index n) {
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  if (window == Window::hann && n > 1)
    for (Eigen::Index j = 0; j < n; ++j) w[j] = 0.5 * (1.0 - std::cos(2.0 * pi * j / static_cast<double>(n - 1)));
  return w;
}

Spectrum amplitude_spectrum(const Eigen::VectorXd& signal, double sample_rate, Window window, int padded_length) {
  const Eigen::Index n = signal.size();
  if (n < 4) throw InputError(fmt::format("spectrum of {} samples: expected at least 4", n));
  if (!signal.allFinite()) throw InputError("spectrum: expected finite samples");
  check_positive(sample_rate, "sample rate");
  if (padded_length != 0 && padded_length < n)
    throw InputError(fmt::format("padded length {}: expected 0 (no padding) or at least the {} samples", padded_length, n));
  const Eigen::Index p = padded_length == 0 ? n : padded_length;

  const Eigen::VectorXd w = window_weights(window, n);
  std::vector<double> x(static_cast<std::size_t>(p), 0.0);
  const double mean = signal.mean();
  for (Eigen::Index j = 0; j < n; ++j) x[static_cast<std::size_t>(j)] = (signal[j] - mean) * w[j];

  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);  // bins 0 .. P/2 of the real input
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);

  Spectrum s;
  s.sample_rate = sample_rate;
  s.signal_length = static_cast<int>(n);
  s.padded_length = static_cast<int>(p);
  const Eigen::Index bins = p / 2 + 1;
  s.magnitude.resize(bins);
  const double scale = 2.0 / w.sum();
  for (Eigen::Index k = 0; k < bins; ++k) s.magnitude[k] = std::abs(X[static_cast<std::size_t>(k)]) * scale;
  s.magnitude[0] *= 0.5;  // DC is not doubled
  return s;
}

double parabolic_vertex_offset(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0)) return 0.0;  // flat or not a maximum: no refinement
  const double d = 0.5 * (a - c) / curvature;
  return std::max(-0.5, std::min(0.5, d));
}

std::optional<SpectralPeak> find_peak(const Spectrum& s, double f_low, double f_high) {
  const Eigen::Index last = s.magnitude.size() - 1;
  const Eigen::Index lo = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(f_low / s.bin_hz())));
  const Eigen::Index hi = std::min<Eigen::Index>(last - 1, static_cast<Eigen::Index>(std::floor(f_high / s.bin_hz())));
  const Eigen::VectorXd& m = s.magnitude;
  Eigen::Index best = -1;
  for (Eigen::Index k = lo; k <= hi; ++k)
    if (m[k] > m[k - 1] && m[k] >= m[k + 1] && (best < 0 || m[k] > m[best])) best = k;
  if (best < 0) return std::nullopt;

  SpectralPeak p;
  p.bin = best;
  p.bin_frequency_hz = s.frequency(best);
  p.frequency_hz = p.bin_frequency_hz;
  p.magnitude = m[best];
  if (m[best - 1] > 0.0 && m[best + 1] > 0.0) {
    // The Hann main lobe is close to a Gaussian, whose log is a parabola.
    const double a = std::log(m[best - 1]), b = std::log(m[best]), c = std::log(m[best + 1]);
    const double d = parabolic_vertex_offset(a, b, c);
    p.frequency_hz = (static_cast<double>(best) + d) * s.bin_hz();
    p.magnitude = std::exp(b - 0.25 * (a - c) * d);
  }
  return p;
}

}  // namespace whip
