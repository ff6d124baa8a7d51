// Windowed, zero-padded amplitude spectra and refined spectral peaks (thesis
// section 5.2.2, figure 5-2; FFT by Eigen's unsupported FFT module).
//
// A segment of N samples at rate R padded to P >= N samples has bins of
// R / P Hz; unpadded (P = N) the bin is 1 / T for a record of T = N / R s, so
// a 40 s segment can only say "a multiple of 0.025 Hz" (the thesis's
// 1.175 Hz = 47 x 0.025). Zero-padding interpolates the same spectrum on a
// finer grid, and a parabola through the log magnitudes of the largest bin and
// its two neighbours places the peak between bins.
#pragma once
#include <optional>

#include <Eigen/Core>

namespace whip {

enum class Window { rectangular, hann };

struct Spectrum {
  double sample_rate = 0.0;  // Hz
  int signal_length = 0;     // N samples of the signal
  int padded_length = 0;     // P >= N (the FFT length)
  // Single-sided amplitude |X_k| * 2 / sum(window), k = 0 .. P/2: a sinusoid of
  // amplitude a at a bin frequency reads a (before padding, leakage aside).
  Eigen::VectorXd magnitude;
  double bin_hz() const { return sample_rate / padded_length; }
  double frequency(Eigen::Index k) const { return static_cast<double>(k) * bin_hz(); }
};

// The mean is removed, then the window applied, then zeros appended to
// `padded_length` (0: no padding). Throws InputError on fewer than 4 samples, a
// non-finite sample, a rate <= 0 or padded_length in (0, N).
Spectrum amplitude_spectrum(const Eigen::VectorXd& signal, double sample_rate, Window window,
                            int padded_length = 0);

// Hann: w_j = 0.5 (1 - cos(2 pi j / (N - 1))), j = 0 .. N-1 (zero at both ends).
Eigen::VectorXd window_weights(Window window, Eigen::Index n);

struct SpectralPeak {
  Eigen::Index bin = 0;        // the largest bin
  double bin_frequency_hz = 0.0;  // its frequency: the raw estimate
  double frequency_hz = 0.0;      // refined between bins
  double magnitude = 0.0;         // refined peak amplitude (from the parabola's vertex)
};

// Offset in bins, in [-1/2, 1/2], of the vertex of the parabola through
// (-1, a), (0, b), (1, c), b the largest: (a - c) / (2 (a - 2b + c)).
double parabolic_vertex_offset(double a, double b, double c);

// The largest local maximum of the magnitude with frequency in [f_low, f_high],
// refined by parabolic interpolation of the log magnitude; nullopt when the band
// holds no local maximum (e.g. a monotone spectrum).
std::optional<SpectralPeak> find_peak(const Spectrum& spectrum, double f_low, double f_high);

}  // namespace whip
