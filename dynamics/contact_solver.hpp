// MuJoCo 2.2.2's soft contacts, solved exactly (issue 39, docs/contacts.md).
// Each contact of condim 3 gives four pyramid edges J = J_n +- mu_k J_t_k
// (mj_instantiateContact) with the impedance, R and D of mj_makeImpedance and
// aref = -B v - K imp dist (mj_referenceConstraint). The acceleration is the
// unique minimiser of the primal cost (engine_solver.c):
//   f(a) = 1/2 (a - a0)^T M (a - a0) + sum_i 1/2 D_i min(0, J_i a - aref_i)^2,
// a0 = M^-1 (tau - K q - B qd - c) the smooth acceleration; found by Newton
// steps with an exact line search (f is piecewise quadratic), so the result is
// MuJoCo's qacc to round-off, not to a solver tolerance.
#pragma once
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/contact_geometry.hpp"
#include "core/data.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/contact_detect.hpp"
#include "dynamics/jacobian.hpp"

namespace whip {

// mj_makeImpedance's getimpedance: the impedance d(dist) for solimp (clamped as getsolparam does).
double contact_impedance(const std::array<double, 5>& solimp, double dist);

class ContactSolver {
 public:
  // Preallocates every buffer and computes MuJoCo's body_invweight0 at q = 0 (mj_setConst).
  ContactSolver(const Model& model, std::shared_ptr<const ContactModel> contacts);

  // Kinematics and contacts at q; with any contact, a0 (ABA without armature),
  // M (CRBA) and the exact minimiser into qacc(), its joint force J^T f into
  // qfrc() (zero without contacts). Allocation-free.
  Status solve(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
               const Vec3& base_acceleration = Vec3::Zero());

  int active() const { return static_cast<int>(contacts_.size()); }  // contacts with dist < 0
  bool overflow() const { return overflow_; }  // more than settings.max_contacts (the rest dropped)
  int iterations() const { return iterations_; }  // Newton steps of the last solve
  const std::vector<Contact>& contacts() const { return contacts_; }
  const Eigen::VectorXd& qacc() const { return qacc_; }
  const Eigen::VectorXd& qfrc() const { return qfrc_; }
  const Eigen::VectorXd& invweight() const { return invweight_; }  // per body + 1 (0: the world)
  const ContactModel& model() const { return *model_; }
  // The last solve's constraint rows (first rows() of each).
  int rows() const { return rows_; }
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& jacobian() const { return J_; }
  const Eigen::VectorXd& aref() const { return aref_; }
  const Eigen::VectorXd& D() const { return D_; }

 private:
  void build_rows(const Model& model, const Data& data, const VectorRef& qd);
  void newton(const Eigen::MatrixXd& M, const Eigen::VectorXd& a0);
  double line_search(const Eigen::MatrixXd& M, const Eigen::VectorXd& a0, bool& crossed);

  std::shared_ptr<const ContactModel> model_;
  std::vector<Contact> contacts_;
  bool overflow_ = false;
  int iterations_ = 0, rows_ = 0;
  Eigen::VectorXd invweight_;
  PointJacobian J1_, J2_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jc_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_;  // rows contiguous
  Eigen::MatrixXd H_;
  Eigen::VectorXd aref_, D_, jar_, Jp_, a0_, qacc_, qfrc_, grad_, p_, Mp_, diff_;
  std::vector<std::pair<double, int>> breaks_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace whip
