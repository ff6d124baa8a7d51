// Convergence order of the fixed-step schemes and CVODE's global error, against
// a converged reference (RK4 at h = 1e-5, itself checked against CVODE at 1e-13).
#include <catch2/catch.hpp>

#include "integrator_fixture.hpp"

using namespace whip;
using namespace whip::test;

namespace {

struct Problem {
  std::string name;
  Model model;
  Inputs inputs;
  Eigen::VectorXd q0, qd0;
};

// The lossless double pendulum, and N = 5 with springs, damping, a torque and
// the eq. 4.1 pivot excitation (its kinks at 0.2 s and 0.6 s on every grid).
std::vector<Problem> problems() {
  std::vector<Problem> out;
  Problem dp{"double pendulum", planar_chain(2, 0.5, 1.0, 0.0, 0.0), {}, Eigen::Vector2d(1.0, -0.5),
             Eigen::Vector2d(0.0, 0.5)};
  out.push_back(dp);
  Problem n5{"N = 5 forced", planar_chain(5, 0.1, 0.1, 0.05, 0.005), {}, Eigen::VectorXd::Zero(5),
             Eigen::VectorXd::Zero(5)};
  n5.q0[0] = 0.3;
  n5.inputs.base = std::make_shared<PivotExcitation>(0.05, 0.2, 0.4);
  n5.inputs.torque = [](double t, const VectorRef&, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) {
    tau.setZero();
    tau[0] = 0.01 * std::sin(3.0 * t) - 0.001 * qd[0];
  };
  out.push_back(n5);
  return out;
}

constexpr double T = 1.0;

Eigen::VectorXd reference(const Problem& p) {
  return final_state(p.model, p.inputs, scheme_options(IntegratorKind::rk4, 1e-5), p.q0, p.qd0, T);
}

double error(const Problem& p, const IntegratorOptions& o, const Eigen::VectorXd& ref) {
  return (final_state(p.model, p.inputs, o, p.q0, p.qd0, T) - ref).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("the reference is converged", "[integrators][convergence]") {
  for (const Problem& p : problems()) {
    const Eigen::VectorXd tight = final_state(p.model, p.inputs, scheme_options(IntegratorKind::cvode, 1e-3, 1e-13),
                                              p.q0, p.qd0, T);
    CAPTURE(p.name);
    CHECK((reference(p) - tight).cwiseAbs().maxCoeff() <= 1e-9);
  }
}

TEST_CASE("global error falls at the expected order: Euler 1, symplectic 2, RK4 4", "[integrators][convergence]") {
  struct Expect {
    IntegratorKind kind;
    double order;
    std::vector<double> steps;
  };
  const std::vector<Expect> expected = {{IntegratorKind::semi_implicit_euler, 1.0, {4e-4, 2e-4, 1e-4, 5e-5}},
                                        {IntegratorKind::symplectic, 2.0, {4e-3, 2e-3, 1e-3, 5e-4}},
                                        {IntegratorKind::rk4, 4.0, {1e-2, 5e-3, 2.5e-3, 1.25e-3}}};
  for (const Problem& p : problems()) {
    const Eigen::VectorXd ref = reference(p);
    for (const Expect& e : expected) {
      std::vector<double> errors;
      for (double h : e.steps) errors.push_back(error(p, scheme_options(e.kind, h), ref));
      const double slope = loglog_slope(e.steps, errors);
      CAPTURE(p.name, to_string(e.kind), errors, slope);
      CHECK(std::abs(slope - e.order) <= 0.25);
      CHECK(errors.back() >= 1e-9);  // well above the reference's own error (~1e-11)
    }
  }
}

TEST_CASE("CVODE's global error at T = 1 s is at most 100 rtol", "[integrators][convergence]") {
  for (const Problem& p : problems()) {
    const Eigen::VectorXd ref = reference(p);
    for (bool adams : {false, true}) {
      for (double rtol : {1e-6, 1e-8}) {
        const double err = error(p, scheme_options(IntegratorKind::cvode, 1e-3, rtol, adams), ref);
        CAPTURE(p.name, adams, rtol, err, err / rtol);
        CHECK(err <= 100.0 * rtol);
      }
    }
  }
}
