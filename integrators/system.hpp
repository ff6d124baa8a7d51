// The right-hand side every scheme evaluates: a model, its inputs and a
// preallocated workspace. Nothing here allocates after construction.
#pragma once
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/contact_solver.hpp"
#include "integrators/inputs.hpp"

namespace whip {

class System {
 public:
  System(const Model& model, Inputs inputs);

  const Model& model() const { return *model_; }
  Data& data() { return data_; }
  const Inputs& inputs() const { return inputs_; }
  int nv() const { return model_->nv; }
  bool has_base() const { return static_cast<bool>(inputs_.base); }

  // The step (or CVODE segment) [lo, hi] being integrated. Inputs are evaluated
  // at t clamped to [lo + inset, hi - inset], and the base acceleration takes its
  // right limit at lo and its left limit at hi: a kink at (or, for fixed steps
  // with inset 1e-9 h, within round-off of) a step boundary never leaks into the step.
  void set_interval(double lo, double hi, double inset = 0.0) {
    lo_ = lo + inset;
    hi_ = hi - inset;
  }
  double input_time(double t) const { return t < lo_ ? lo_ : (t > hi_ ? hi_ : t); }
  Vec3 base_acceleration(double t) const;

  // Applied torques at (t, q, qd) into tau(); zero without a callback.
  const Eigen::VectorXd& torque(double t, const VectorRef& q, const VectorRef& qd);
  const Eigen::VectorXd& tau() const { return tau_; }

  // qdd into data().qdd: ABA with torque(t, q, qd), the base acceleration at t,
  // and an optional armature (implicit damping). Counts one evaluation.
  Status acceleration(double t, const VectorRef& q, const VectorRef& qd, const Eigen::VectorXd* armature = nullptr);

  // Power of the inputs in the pivot's frame (the energy balance, see
  // simulation.hpp): tau.qd - qd^T B qd - a_base . P_rel(q, qd).
  double input_power(double t, const VectorRef& q, const VectorRef& qd, const VectorRef& tau);

  // The contact solver of the last acceleration() (null without inputs().contacts).
  const ContactSolver* contacts() const { return contacts_ ? &*contacts_ : nullptr; }

  long evaluations() const { return evaluations_; }
  void count_evaluation() { ++evaluations_; }
  void reset_evaluations() { evaluations_ = 0; }

 private:
  const Model* model_;
  Inputs inputs_;
  Data data_;
  Eigen::VectorXd tau_;
  std::optional<ContactSolver> contacts_;  // issue 39: J^T f joins tau in acceleration()
  Eigen::VectorXd tau_contact_;
  double lo_ = -std::numeric_limits<double>::infinity(), hi_ = std::numeric_limits<double>::infinity();
  long evaluations_ = 0;
};

}  // namespace whip
