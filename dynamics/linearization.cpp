#include "dynamics/linearization.hpp"

#include "core/constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"

namespace whip {

namespace {


void require_planar_chain(const WhipSpec& whip, double gravity) {
  whip.validate();
  if (whip.spatial)
    throw InputError("the analytic linearisation (appendix A) is for a planar whip: expected a planar whip or the engine linearisation");
  if (!(gravity >= 0.0) || !std::isfinite(gravity))
    throw InputError("gravity must be finite and >= 0, got " + std::to_string(gravity));
}

// Scale the shape so that its largest-modulus entry is 1, and return the real part.
Eigen::VectorXd normalised_shape(const Eigen::VectorXcd& v) {
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  if (std::abs(v[imax]) == 0.0) return Eigen::VectorXd::Zero(v.size());
  return (v / v[imax]).real();
}

}  // namespace

void check_dense_size(Eigen::Index n) {
  if (n > max_dense_dof)
    throw InputError(fmt::format("the linearisation has {} DOF: expected at most {} for its dense eigen-decomposition "
                                 "(O(n^3) time; the size budget)",
                                 n, max_dense_dof));
  check_memory(2 * n, 2 * n, sizeof(double), "the state matrix");
}

Eigen::MatrixXd relative_to_absolute(int n) {
  return Eigen::MatrixXd::Ones(n, n).triangularView<Eigen::Lower>();
}

ChainMatrices absolute_chain_matrices(const WhipSpec& whip, double gravity) {
  require_planar_chain(whip, gravity);
  const int n = whip.nodes();
  // outboard[i] = sum_{k >= i} m_k (0-based).
  std::vector<double> outboard(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = n - 1; i >= 0; --i) outboard[i] = outboard[i + 1] + whip.mass[i];
  ChainMatrices c;
  c.M.resize(n, n);
  c.G = Eigen::MatrixXd::Zero(n, n);
  c.K = Eigen::MatrixXd::Zero(n, n);
  c.B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c.M(i, j) = whip.length[i] * whip.length[j] * outboard[std::max(i, j)];
    c.M(i, i) += 0.4 * whip.mass[i] * whip.node_radius * whip.node_radius;  // sphere about its centre
    c.G(i, i) = gravity * whip.length[i] * outboard[i];
    const double k_next = i + 1 < n ? whip.stiffness[i + 1] : 0.0;
    const double b_next = i + 1 < n ? whip.damping[i + 1] : 0.0;
    c.K(i, i) = whip.stiffness[i] + k_next;
    c.B(i, i) = whip.damping[i] + b_next;
    if (i + 1 < n) {
      c.K(i, i + 1) = c.K(i + 1, i) = -k_next;
      c.B(i, i + 1) = c.B(i + 1, i) = -b_next;
    }
  }
  return c;
}

ChainMatrices relative_chain_matrices(const WhipSpec& whip, double gravity) {
  const ChainMatrices a = absolute_chain_matrices(whip, gravity);
  const Eigen::MatrixXd R = relative_to_absolute(whip.nodes());
  ChainMatrices c;
  // Symmetrised: the products' summation order leaves round-off asymmetry.
  const auto congruent = [&R](const Eigen::MatrixXd& X) -> Eigen::MatrixXd {
    const Eigen::MatrixXd Y = R.transpose() * X * R;
    return 0.5 * (Y + Y.transpose());
  };
  c.M = congruent(a.M);
  c.G = congruent(a.G);
  // R^T (R^-T diag(k) R^-1) R = diag(k) exactly; build it exactly rather than by products.
  c.K = Eigen::Map<const Eigen::VectorXd>(whip.stiffness.data(), whip.nodes()).asDiagonal();
  c.B = Eigen::Map<const Eigen::VectorXd>(whip.damping.data(), whip.nodes()).asDiagonal();
  return c;
}

Linearization linearize_analytic(const WhipSpec& whip, double gravity) {
  check_dense_size(whip.nodes());
  const ChainMatrices c = relative_chain_matrices(whip, gravity);
  Linearization lin;
  lin.M = c.M;
  lin.stiffness = c.K + c.G;
  lin.damping = c.B;
  const Eigen::LLT<Eigen::MatrixXd> llt(lin.M);
  if (llt.info() != Eigen::Success) throw LinearizationError("the mass matrix is not positive definite");
  lin.dqdd_dq = -llt.solve(lin.stiffness);
  lin.dqdd_dqd = -llt.solve(lin.damping);
  return lin;
}

Linearization linearize_engine(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                               const Eigen::VectorXd& tau0, const LinearizeOptions& options) {
  const int n = model.nv;
  check_dense_size(n);
  if (q0.size() != model.nq || qd0.size() != n || tau0.size() != n)
    throw InputError("linearisation point has the wrong size for a model with nq = " + std::to_string(model.nq) +
                     ", nv = " + std::to_string(n));
  if (!(options.position_step > 0.0) || !(options.velocity_step > 0.0))
    throw InputError("finite-difference steps must be > 0");
  Data data(model);
  Linearization lin;
  lin.dqdd_dq.resize(n, n);
  lin.dqdd_dqd.resize(n, n);
  Eigen::VectorXd plus(n), minus(n);
  const auto qdd = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& out) {
    if (aba(model, data, q, qd, tau0) != Status::ok)
      throw LinearizationError("singular state at joint " + std::to_string(data.singular_joint) +
                               " while linearising");
    out = data.qdd;
  };
  // Positions in tangent coordinates: q0 (+) (+-h e_j) (dynamics/configuration.hpp),
  // a hinge angle +-h or a direction node turned by +-h about its rate axis j.
  for (int j = 0; j < n; ++j) {
    const Joint& jt = model.joint[j];
    const bool hinge = jt.nq == 1;  // not a direction node's or a ball joint's part
    const double h = options.position_step * (hinge ? std::max(1.0, std::abs(q0[jt.iq])) : 1.0);
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j);
    Eigen::VectorXd q = q0;
    integrate_configuration(model, q, e, h);
    qdd(q, qd0, plus);
    q = q0;
    integrate_configuration(model, q, e, -h);
    qdd(q, qd0, minus);
    lin.dqdd_dq.col(j) = (plus - minus) / (2.0 * h);
  }
  for (int j = 0; j < n; ++j) {
    const double h = options.velocity_step * std::max(1.0, std::abs(qd0[j]));
    Eigen::VectorXd qd = qd0;
    qd[j] = qd0[j] + h;
    qdd(q0, qd, plus);
    qd[j] = qd0[j] - h;
    qdd(q0, qd, minus);
    lin.dqdd_dqd.col(j) = (plus - minus) / (2.0 * h);
  }
  lin.M = crba(model, data, q0);
  lin.stiffness = -lin.M * lin.dqdd_dq;
  lin.damping = -lin.M * lin.dqdd_dqd;
  return lin;
}

Linearization linearize_engine(const Model& model, const LinearizeOptions& options) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nv);
  return linearize_engine(model, neutral_configuration(model), z, z, options);
}

Eigen::MatrixXd state_matrix(const Linearization& lin) {
  const Eigen::Index n = lin.dqdd_dq.rows();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = lin.dqdd_dq;
  A.bottomRightCorner(n, n) = lin.dqdd_dqd;
  return A;
}

ModalAnalysis modal_analysis(const Linearization& lin) {
  const Eigen::Index n = lin.M.rows();
  check_dense_size(n);
  ModalAnalysis out;
  const double scale = std::sqrt(lin.stiffness.cwiseAbs().maxCoeff() * lin.M.cwiseAbs().maxCoeff());
  const double bmax = lin.damping.size() ? lin.damping.cwiseAbs().maxCoeff() : 0.0;
  const bool finite = lin.M.allFinite() && lin.stiffness.allFinite() && lin.damping.allFinite();
  if (!finite) throw LinearizationError("the linearised matrices are not finite");
  out.undamped = bmax <= 1e-12 * scale;

  if (out.undamped) {
    // S phi = omega^2 M phi with S symmetrised (the engine's S is symmetric to
    // round-off; the analytic one exactly).
    const Eigen::MatrixXd S = 0.5 * (lin.stiffness + lin.stiffness.transpose());
    const Eigen::MatrixXd M = 0.5 * (lin.M + lin.M.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(S, M);
    if (ges.info() != Eigen::Success) throw LinearizationError("the generalised symmetric eigen-solve failed");
    for (Eigen::Index i = 0; i < n; ++i) {
      const double w2 = ges.eigenvalues()[i];
      if (w2 > 0.0) {
        Mode m;
        const double w = std::sqrt(w2);
        m.eigenvalue = {0.0, w};
        m.frequency_hz = w / (2.0 * pi);
        m.decay_time_s = std::numeric_limits<double>::infinity();
        m.damping_ratio = 0.0;
        m.undamped = true;
        m.shape = normalised_shape(ges.eigenvectors().col(i).cast<std::complex<double>>());
        out.modes.push_back(std::move(m));
      } else {
        // omega^2 <= 0: lambda = +-sqrt(-omega^2) (a neutral or unstable direction).
        const double r = std::sqrt(-w2);
        out.real_eigenvalues.push_back(-r);
        out.real_eigenvalues.push_back(r);
      }
    }
  } else {
    const Eigen::MatrixXd A = state_matrix(lin);
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
    if (es.info() != Eigen::Success) throw LinearizationError("the eigen-decomposition of the state matrix failed");
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      const std::complex<double> lam = es.eigenvalues()[i];
      if (std::abs(lam.imag()) <= 1e-10 * std::abs(lam)) {
        out.real_eigenvalues.push_back(lam.real());
        continue;
      }
      if (lam.imag() < 0.0) continue;  // its conjugate is reported
      Mode m;
      m.eigenvalue = lam;
      m.frequency_hz = lam.imag() / (2.0 * pi);
      m.decay_time_s = lam.real() != 0.0 ? -1.0 / lam.real() : std::numeric_limits<double>::infinity();  // < 0: growing
      m.damping_ratio = -lam.real() / std::abs(lam);
      m.shape = normalised_shape(es.eigenvectors().col(i).head(n));
      out.modes.push_back(std::move(m));
    }
  }
  std::sort(out.modes.begin(), out.modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  std::sort(out.real_eigenvalues.begin(), out.real_eigenvalues.end());
  return out;
}

}  // namespace whip
