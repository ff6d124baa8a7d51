#include "optimize/signal/modal_fit.hpp"

#include "core/constants.hpp"

#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <fmt/format.h>

#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/linearization.hpp"

namespace whip {

namespace {

// Undamped lowest mode: omega_1^2 and its shape phi (M-orthonormal) for b = 0.
double lowest_omega2(int n, double l, double m, double k, double g, Eigen::VectorXd* phi, Eigen::MatrixXd* M) {
  const Linearization lin = linearize_analytic(WhipSpec::uniform(n, l, m, k, 0.0), g);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(lin.stiffness, lin.M);
  if (phi) *phi = ges.eigenvectors().col(0);
  if (M) *M = lin.M;
  return ges.eigenvalues()[0];
}

struct Residual {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const ModalFitTarget* target = nullptr;
  double l = 0.0, m = 0.0;
  mutable int evaluations = 0;

  int inputs() const { return 2; }
  int values() const { return 2; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    ++evaluations;
    const double k = std::exp(x[0]), b = std::exp(x[1]);
    double f = 0.0, tau = 0.0;
    if (!std::isfinite(k) || !std::isfinite(b) ||
        !lowest_mode(WhipSpec::uniform(target->nodes, l, m, k, b), target->gravity, f, tau)) {
      r.setConstant(10.0);  // no underdamped mode: far from the target
      return 0;
    }
    r[0] = f / target->frequency_hz - 1.0;
    r[1] = tau / target->decay_time_s - 1.0;
    return 0;
  }
};

}  // namespace

void ModalFitTarget::validate() const {
  check_positive(frequency_hz, "frequency");
  check_positive(decay_time_s, "decay time");
  if (nodes < 1 || nodes > 2000) throw InputError("nodes " + std::to_string(nodes) + ": expected 1 <= N <= 2000");
  check_positive(total_length, "total length");
  check_positive(total_mass, "total mass");
  check_positive(gravity, "gravity");
  // A whip's lowest mode: the measured values of a physical whip, and model values each node can hold.
  const auto at_most = [](double x, double limit, const char* what, const char* unit) {
    if (!(x <= limit))
      throw InputError(fmt::format("{} {}: expected at most {:g} {} (a measured whip's)", what, x, limit, unit));
  };
  at_most(frequency_hz, 1e3, "frequency", "Hz");
  at_most(decay_time_s, 1e6, "decay time", "s");
  at_most(total_length, max_model_value, "total length", "m");
  at_most(total_mass, max_model_value, "total mass", "kg");
}

bool lowest_mode(const WhipSpec& whip, double gravity, double& frequency_hz, double& decay_time_s) {
  const ModalAnalysis modal = modal_analysis(linearize_analytic(whip, gravity));
  if (modal.modes.empty()) return false;
  // The least-damped oscillation (longest decay time). Lowest in frequency too
  // for these chains, but near-coalescing overdamped eigenvalues form complex
  // pairs (damping ratio ~0.9-1) that can fall below it in frequency, e.g.
  // N = 39, k = 0.117: 0.44877 Hz at zeta 0.988 next to the 0.44877 Hz, zeta 0.012 mode.
  const Mode* best = &modal.modes.front();
  for (const Mode& m : modal.modes)
    if (m.decay_time_s > best->decay_time_s) best = &m;
  frequency_hz = best->frequency_hz;
  decay_time_s = best->decay_time_s;
  return true;
}

double lowest_undamped_frequency(int nodes, double length, double mass, double stiffness, double gravity) {
  const double w2 = lowest_omega2(nodes, length, mass, stiffness, gravity, nullptr, nullptr);
  return w2 > 0.0 ? std::sqrt(w2) / (2.0 * pi) : 0.0;
}

ModalFitResult fit_lowest_mode(const ModalFitTarget& target) {
  target.validate();
  const int n = target.nodes;
  const double l = target.total_length / n, m = target.total_mass / n, g = target.gravity;
  ModalFitResult res;
  res.zero_stiffness_frequency_hz = lowest_undamped_frequency(n, l, m, 0.0, g);
  // Damping lowers the frequency, so F must exceed the undamped k = 0 frequency.
  if (!(target.frequency_hz > res.zero_stiffness_frequency_hz)) {
    res.message = "no positive (k, b): the frequency " + std::to_string(target.frequency_hz) +
                  " Hz is not above the k = 0 frequency " + std::to_string(res.zero_stiffness_frequency_hz) +
                  " Hz of this chain (gravity alone is stiffer)";
    return res;
  }
  res.feasible = true;

  // Start k0: omega_1(k0)^2 = |lambda|^2 = (2 pi F)^2 + 1/tau^2, by bisection (omega_1^2 increases with k).
  const double w2_target = std::pow(2.0 * pi * target.frequency_hz, 2) + 1.0 / (target.decay_time_s * target.decay_time_s);
  double lo = 0.0, hi = m * l * l * w2_target + 1e-12;  // k / (m l^2) alone reaches omega^2 at N = 1
  while (lowest_omega2(n, l, m, hi, g, nullptr, nullptr) < w2_target && hi < 1e12) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (lowest_omega2(n, l, m, mid, g, nullptr, nullptr) < w2_target ? lo : hi) = mid;
  }
  const double k0 = std::max(0.5 * (lo + hi), 1e-12);
  Eigen::VectorXd phi;
  Eigen::MatrixXd M;
  lowest_omega2(n, l, m, k0, g, &phi, &M);
  const double b0 = 2.0 * phi.dot(M * phi) / (target.decay_time_s * phi.squaredNorm());
  // Damping shifts the frequency (B = b I is not proportional to M; here it
  // raises it), and f depends only weakly on k where gravity dominates, so
  // correct k0 at fixed b0: bisection on the damped frequency f_1(k, b0) = F.
  // Without this LM can step to k -> 0 for N ~ 40.
  double k_start = k0;
  {
    const auto f_at = [&](double k, double& f) {
      double tau = 0.0;
      return lowest_mode(WhipSpec::uniform(n, l, m, k, b0), g, f, tau);
    };
    double f_lo = 0.0, f_hi = 0.0;
    double a = 0.0, c = k0;
    bool ok = f_at(a, f_lo) && f_at(c, f_hi);
    for (int it = 0; ok && f_hi < target.frequency_hz && it < 60; ++it) {
      a = c;
      c *= 2.0;
      ok = f_at(c, f_hi);
    }
    if (ok && f_lo < target.frequency_hz && f_hi >= target.frequency_hz) {
      for (int it = 0; it < 60 && c - a > 1e-12 * c; ++it) {
        const double mid = 0.5 * (a + c);
        double fm = 0.0;
        if (!f_at(mid, fm)) break;
        (fm < target.frequency_hz ? a : c) = mid;
      }
      k_start = std::max(0.5 * (a + c), 1e-12);
    }
  }
  res.start_stiffness = k_start;
  res.start_damping = b0;

  Residual fn;
  fn.target = &target;
  fn.l = l;
  fn.m = m;
  Eigen::NumericalDiff<Residual, Eigen::Central> nd(fn);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residual, Eigen::Central>> lm(nd);
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 2000;
  Eigen::VectorXd x(2);
  x << std::log(k_start), std::log(b0);
  lm.minimize(x);
  Eigen::VectorXd r(2);
  nd(x, r);
  res.evaluations = nd.evaluations;
  res.stiffness = std::exp(x[0]);
  res.damping = std::exp(x[1]);
  const bool has_mode =
      lowest_mode(WhipSpec::uniform(n, l, m, res.stiffness, res.damping), g, res.frequency_hz, res.decay_time_s);
  res.converged = has_mode && std::isfinite(res.stiffness) && std::isfinite(res.damping) && res.stiffness > 0.0 &&
                  res.damping > 0.0 && r.cwiseAbs().maxCoeff() < 1e-9;
  if (!res.converged)
    res.message = "Levenberg-Marquardt did not reach the target (relative residuals " + std::to_string(r[0]) + ", " +
                  std::to_string(r[1]) + ")";
  return res;
}

}  // namespace whip
