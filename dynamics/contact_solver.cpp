#include "dynamics/contact_solver.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"

namespace whip {
namespace {

constexpr double min_val = 1e-15;                  // mjMINVAL
constexpr double min_imp = 0.0001, max_imp = 0.9999;  // mjMINIMP, mjMAXIMP
constexpr int max_newton = 100;

double clamp_imp(double x) { return std::min(max_imp, std::max(min_imp, x)); }

}  // namespace

// getimpedance (engine_core_constraint.c) with getsolparam's clamps: the
// sigmoid y(x) = x^p / mid^(p-1) below the midpoint, 1 - (1-x)^p / (1-mid)^(p-1)
// above it, x = |dist| / width, imp = dmin + y (dmax - dmin).
double contact_impedance(const std::array<double, 5>& solimp, double dist) {
  const double d0 = clamp_imp(solimp[0]), d1 = clamp_imp(solimp[1]), width = std::max(0.0, solimp[2]);
  const double mid = clamp_imp(solimp[3]), power = std::max(1.0, solimp[4]);
  if (d0 == d1 || width <= min_val) return 0.5 * (d0 + d1);
  const double x = std::abs(dist / width);
  if (x >= 1 || x <= 0) return x >= 1 ? d1 : d0;
  double y = x;
  if (power != 1) {
    if (x <= mid)
      y = std::pow(x, power) / std::pow(mid, power - 1);
    else
      y = 1 - std::pow(1 - x, power) / std::pow(1 - mid, power - 1);
  }
  return d0 + y * (d1 - d0);
}

ContactSolver::ContactSolver(const Model& model, std::shared_ptr<const ContactModel> contacts)
    : model_(std::move(contacts)), llt_(model.nv) {
  const int nv = model.nv;
  const int max_rows = 4 * model_->settings.max_contacts;
  contacts_.reserve(static_cast<std::size_t>(model_->settings.max_contacts));
  breaks_.reserve(static_cast<std::size_t>(max_rows));
  J1_.setZero(3, nv);
  J2_.setZero(3, nv);
  Jc_.setZero(3, nv);
  J_.setZero(max_rows, nv);
  H_.setZero(nv, nv);
  for (Eigen::VectorXd* v : {&aref_, &D_, &jar_, &Jp_}) v->setZero(max_rows);
  for (Eigen::VectorXd* v : {&a0_, &qacc_, &qfrc_, &grad_, &p_, &Mp_, &diff_}) v->setZero(nv);
  // mj_setConst: body_invweight0 = tr(J_com M^-1 J_com^T) / 3 at qpos0.
  Data d(model);
  const Eigen::VectorXd q0 = neutral_configuration(model);
  forward_kinematics(model, d, q0);
  const Eigen::MatrixXd& M = crba(model, d, q0);
  const Eigen::LLT<Eigen::MatrixXd> m_llt(M);
  invweight_.setZero(nv + 1);
  for (int b = 0; b < nv; ++b) {
    point_jacobian(model, d, b, model.inertia[static_cast<std::size_t>(b)].com, J1_);
    const Eigen::MatrixXd MinvJt = m_llt.solve(J1_.transpose());
    invweight_[b + 1] = (J1_ * MinvJt).trace() / 3.0;
  }
}

void ContactSolver::build_rows(const Model& model, const Data& data, const VectorRef& qd) {
  const ContactSettings& s = model_->settings;
  const double dmax = clamp_imp(s.solimp[1]);
  const double timeconst = std::max(s.solref[0], 2.0 * s.timestep);  // refsafe
  const double K = 1.0 / std::max(min_val, dmax * dmax * timeconst * timeconst * s.solref[1] * s.solref[1]);
  const double B = 2.0 / std::max(min_val, dmax * timeconst);
  const double f0 = std::max(1e-5, s.friction[0]), f1 = std::max(1e-5, s.friction[1]);  // mjMINMU
  const double mu = f0 * std::sqrt(1.0 / std::max(min_val, s.impratio));
  rows_ = 0;
  for (const Contact& c : contacts_) {
    // mj_jacDifPair: the point's Jacobian on body 2 minus on body 1, rotated to the contact frame.
    J1_.setZero();
    J2_.setZero();
    for (const auto& [b, J] : {std::pair<int, PointJacobian*>{c.body1, &J1_}, {c.body2, &J2_}}) {
      if (b < 0) continue;
      const std::size_t i = static_cast<std::size_t>(b);
      point_jacobian(model, data, b, data.world_rotation[i].transpose() * (c.pos - data.world_position[i]), *J);
    }
    J2_ -= J1_;
    Jc_.noalias() = c.frame * J2_;
    // mj_diagApprox (pyramidal): tran (1 + mu_0^2); mj_makeImpedance: R = (1 - imp)/imp diagApprox,
    // then Rpy = 2 mu^2 R on every edge, D = 1 / Rpy.
    const double tran = invweight_[c.body1 + 1] + invweight_[c.body2 + 1];
    const double imp = contact_impedance(s.solimp, c.dist);
    const double R0 = std::max(min_val, (1.0 - imp) * tran * (1.0 + f0 * f0) / imp);
    const double D = 1.0 / (2.0 * mu * mu * R0);
    const double fr[2] = {f0, f1};
    for (int k = 0; k < 2; ++k)
      for (const double sign : {1.0, -1.0}) {
        J_.row(rows_) = Jc_.row(0) + sign * fr[k] * Jc_.row(k + 1);
        aref_[rows_] = -B * J_.row(rows_).dot(qd) - K * imp * c.dist;  // mj_referenceConstraint
        D_[rows_] = D;
        ++rows_;
      }
  }
}

Status ContactSolver::solve(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& tau, const Vec3& base_acceleration) {
  forward_kinematics(model, data, q);
  overflow_ = !detect_contacts(*model_, data, contacts_);
  iterations_ = 0;
  rows_ = 0;
  if (contacts_.empty()) {
    qfrc_.setZero();
    return Status::ok;
  }
  AbaOptions smooth;
  smooth.base_acceleration = base_acceleration;
  const Status st = aba(model, data, q, qd, tau, smooth);
  if (st != Status::ok) return st;
  a0_ = data.qdd;
  const Eigen::MatrixXd& M = crba(model, data, q);
  forward_kinematics(model, data, q);
  build_rows(model, data, qd);
  newton(M, a0_);
  diff_ = qacc_ - a0_;
  qfrc_.noalias() = M * diff_;
  return Status::ok;
}

// Newton on the convex piecewise quadratic f (engine_solver.c's objective): the
// Hessian of the current active set, an exact line search; it stops when the
// step stays inside one piece (the minimiser of that piece is f's).
void ContactSolver::newton(const Eigen::MatrixXd& M, const Eigen::VectorXd& a0) {
  const int n = rows_;
  qacc_ = a0;
  for (iterations_ = 1; iterations_ <= max_newton; ++iterations_) {
    jar_.head(n).noalias() = J_.topRows(n) * qacc_;
    jar_.head(n) -= aref_.head(n);
    H_ = M;
    diff_ = qacc_ - a0;
    grad_.noalias() = M * diff_;
    for (int i = 0; i < n; ++i) {
      if (!(jar_[i] < 0.0)) continue;
      H_.selfadjointView<Eigen::Lower>().rankUpdate(J_.row(i).transpose(), D_[i]);
      grad_ += (D_[i] * jar_[i]) * J_.row(i).transpose();
    }
    llt_.compute(H_);
    p_ = -grad_;
    llt_.solveInPlace(p_);
    if (p_.lpNorm<Eigen::Infinity>() == 0.0) return;
    bool crossed = false;
    const double alpha = line_search(M, a0, crossed);
    qacc_.noalias() += alpha * p_;
    if (!crossed) return;
  }
}

// The exact minimiser along p: f'(alpha) is piecewise linear and increasing,
// with a kink where a row's J a - aref changes sign.
double ContactSolver::line_search(const Eigen::MatrixXd& M, const Eigen::VectorXd& a0, bool& crossed) {
  const int n = rows_;
  Jp_.head(n).noalias() = J_.topRows(n) * p_;
  Mp_.noalias() = M * p_;
  diff_ = qacc_ - a0;
  double c = Mp_.dot(diff_), s = Mp_.dot(p_);
  breaks_.clear();
  for (int i = 0; i < n; ++i) {
    const bool active = jar_[i] < 0.0 || (jar_[i] == 0.0 && Jp_[i] < 0.0);
    if (active) {
      c += D_[i] * Jp_[i] * jar_[i];
      s += D_[i] * Jp_[i] * Jp_[i];
    }
    if (Jp_[i] != 0.0 && -jar_[i] / Jp_[i] > 0.0 && (active ? Jp_[i] > 0.0 : Jp_[i] < 0.0))
      breaks_.emplace_back(-jar_[i] / Jp_[i], i);
  }
  std::sort(breaks_.begin(), breaks_.end());
  crossed = false;
  for (const auto& [at, i] : breaks_) {
    if (-c / s <= at) return -c / s;
    crossed = true;
    const double sign = Jp_[i] < 0.0 ? 1.0 : -1.0;  // becomes active : inactive
    c += sign * D_[i] * Jp_[i] * jar_[i];
    s += sign * D_[i] * Jp_[i] * Jp_[i];
  }
  return -c / s;
}

}  // namespace whip
