// A sinusoid in joint space under a smooth window (thesis §9.2: "superimposing
// oscillations with discrete movements"):
//   x(t) = A w(u) sin(2 pi f (t - start) + psi),  u = (t - start) / duration,
// with the window w(u) = sin^2(pi u) on [0, 1] and 0 outside, so that w = w' = 0
// at both ends: the oscillation starts and ends at rest.
#pragma once
#include <Eigen/Core>

namespace whip {

double oscillation_window(double u);       // sin^2(pi u) on [0, 1], 0 outside
double oscillation_window_rate(double u);  // dw/du = pi sin(2 pi u) on [0, 1], 0 outside

struct WindowedOscillation {
  Eigen::VectorXd amplitude;  // A per coordinate [rad]
  double frequency = 1.0;     // f [Hz]
  double phase = 0.0;         // psi [rad]
  double start = 0.0;         // window start [s]
  double duration = 1.0;      // window length [s] (> 0)

  // Adds x(t) to phi and dx/dt to phid. Allocates nothing.
  void accumulate(double t, Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> phid) const;
};

}  // namespace whip
