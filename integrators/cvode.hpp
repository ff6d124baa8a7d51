// SUNDIALS CVODE (6.4): BDF by default or Adams-Moulton, Newton with the dense
// linear solver, user rtol/atol. Outputs come from CVODE's dense output at the
// requested times; every input breakpoint is a stop time (CVodeSetStopTime)
// followed by CVodeReInit, so no step crosses a kink. reset() re-initialises
// (CVodeReInit) the same solver between runs. The work integrals are two more
// state components, excluded from error control.
#pragma once
#include <memory>

#include "integrators/integrator.hpp"

namespace whip {

class Cvode final : public Integrator {
 public:
  Cvode(System system, const IntegratorOptions& options);
  ~Cvode() override;
  const char* name() const override { return "cvode"; }
  bool fixed_step() const override { return false; }
  void reset(double t0, const VectorRef& q, const VectorRef& qd) override;
  StepStatus advance_to(double t_out) override;
  IntegratorStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace whip
