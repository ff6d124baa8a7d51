#include "optimize/signal/damped_sine_fit.hpp"

#include "core/constants.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <nlopt.hpp>

#include "core/error.hpp"

namespace whip {
namespace {


struct Samples {
  const Eigen::VectorXd* t;
  const Eigen::VectorXd* x;
  int evaluations = 0;
};

DampedSine from_vector(const std::vector<double>& p) { return {p[0], p[1], p[2], p[3]}; }

double sum_squared_error(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const DampedSine& c) {
  double s = 0.0;
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    const double r = x[j] - c(t[j]);
    s += r * r;
  }
  return s;
}

double objective(const std::vector<double>& p, std::vector<double>& /*grad: derivative-free*/, void* data) {
  auto* d = static_cast<Samples*>(data);
  ++d->evaluations;
  return sum_squared_error(*d->t, *d->x, from_vector(p));
}

// C >= 0 and phi in (-pi, pi]: the same curve.
DampedSine canonical(DampedSine c) {
  if (c.amplitude < 0.0) {
    c.amplitude = -c.amplitude;
    c.phase += pi;
  }
  c.phase = std::remainder(c.phase, 2.0 * pi);
  if (c.phase <= -pi) c.phase += 2.0 * pi;
  return c;
}

void check_samples(const Eigen::VectorXd& t, const Eigen::VectorXd& x) {
  if (t.size() != x.size())
    throw InputError(fmt::format("damped-sine fit: {} times and {} values, expected equal counts", t.size(), x.size()));
  if (t.size() < 8) throw InputError(fmt::format("damped-sine fit of {} samples: expected at least 8", t.size()));
  if (!t.allFinite() || !x.allFinite()) throw InputError("damped-sine fit: expected finite samples");
}

}  // namespace

double DampedSine::operator()(double t) const {  // eq. 6.1
  return amplitude * std::exp(-decay_rate * t) * std::sin(2.0 * pi * frequency_hz * t + phase);
}

double DampedSine::decay_time() const {
  return decay_rate > 0.0 ? 1.0 / decay_rate : std::numeric_limits<double>::infinity();
}

DampedSine damped_sine_start(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double frequency_hz) {
  check_samples(t, x);
  const Eigen::Index n = t.size(), q = n / 4;
  const double rms1 = std::sqrt(x.head(q).squaredNorm() / q), rms4 = std::sqrt(x.tail(q).squaredNorm() / q);
  const double span = t[n - 1] - t[0];
  DampedSine c;
  c.frequency_hz = frequency_hz;
  if (rms1 > 0.0 && rms4 > 0.0 && span > 0.0) c.decay_rate = std::max(0.0, std::log(rms1 / rms4) / (0.75 * span));
  // x ~ e^(-sigma t) (a sin + b cos) = C e^(-sigma t) sin(. + phi), a = C cos phi, b = C sin phi.
  Eigen::MatrixXd basis(n, 2);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double e = std::exp(-c.decay_rate * t[j]), w = 2.0 * pi * frequency_hz * t[j];
    basis(j, 0) = e * std::sin(w);
    basis(j, 1) = e * std::cos(w);
  }
  const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(x);
  c.amplitude = std::hypot(ab[0], ab[1]);
  c.phase = std::atan2(ab[1], ab[0]);
  return c;
}

DampedSineFit fit_damped_sine(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const DampedSine& start,
                              const DampedSineFitOptions& options) {
  check_samples(t, x);
  const double span = t[t.size() - 1] - t[0];
  Samples data{&t, &x};
  DampedSineFit out;
  out.start = start;
  std::vector<double> p = {start.amplitude, std::max(0.0, start.decay_rate), std::max(0.0, start.frequency_hz),
                           start.phase};
  // Simplex size: a tenth of the amplitude and rate, a quarter of a raw FFT bin 1/T, 0.1 rad.
  const double scale = x.cwiseAbs().maxCoeff();
  const std::vector<double> step = {0.1 * std::max(std::abs(p[0]), 1e-3 * scale + 1e-300),
                                    0.1 * std::max(p[1], 1.0 / span), 0.25 / span, 0.1};
  double best = std::numeric_limits<double>::infinity();
  // Nelder-Mead can stall on a degenerate simplex; a restart at the first run's
  // end with a fresh simplex is the usual remedy (fminsearch users do the same).
  for (int run = 0; run < 2; ++run) {
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 4);
    opt.set_lower_bounds({-HUGE_VAL, 0.0, 0.0, -HUGE_VAL});
    opt.set_min_objective(objective, &data);
    opt.set_xtol_rel(options.xtol_rel);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(options.max_evaluations);
    opt.set_initial_step(step);
    double value = 0.0;
    try {
      const nlopt::result r = opt.optimize(p, value);
      out.converged = r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS;
      out.message = out.converged ? "" : fmt::format("Nelder-Mead stopped by its limit of {} evaluations",
                                                     options.max_evaluations);
    } catch (const std::exception& e) {  // NLopt's roundoff_limited and the like
      if (run == 0) {
        out.converged = false;
        out.message = fmt::format("Nelder-Mead failed: {}", e.what());
      }
      break;  // a failed restart keeps the first run's result
    }
    if (!(value < best * (1.0 - 1e-12))) break;  // the restart gained nothing
    best = value;
  }
  out.fit = canonical(from_vector(p));
  out.evaluations = data.evaluations;
  out.rms_residual = std::sqrt(sum_squared_error(t, x, out.fit) / static_cast<double>(t.size()));
  return out;
}

}  // namespace whip
