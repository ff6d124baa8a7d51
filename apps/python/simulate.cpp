// whip.simulate: one run of the C++ simulator (integrators/simulation.hpp)
// with the GIL released; the samples come back as numpy arrays.
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "integrators/inputs.hpp"
#include "integrators/simulation.hpp"

namespace whip::python {
namespace {

struct SimulateArgs {
  std::optional<Eigen::VectorXd> q0, qd0;
  double duration = 1.0, sample_rate = SimulationOptions{}.sample_rate, energy_tolerance = 0.05;
  std::string integrator = "semi-implicit-euler";
  double dt = 1e-4, rtol = 1e-8, atol = 1e-10;
  std::optional<double> amplitude;  // the pivot excitation of eq. 4.1
  double start = 1.5, width = 0.1;
};

py::object to_result(const SimulationResult& r) {
  const Trajectory& tr = r.trajectory;
  const int n = tr.rows, nv = tr.nv, nq = tr.nq;
  py::dict d;
  d["t"] = Eigen::VectorXd(tr.samples.col(0).head(n));
  d["q"] = Eigen::MatrixXd(tr.samples.block(0, tr.col_q(0), n, nq));
  d["qd"] = Eigen::MatrixXd(tr.samples.block(0, tr.col_qd(0), n, nv));
  d["energies"] = Eigen::MatrixXd(tr.samples.block(0, tr.col_kinetic(), n, 4));  // kinetic, gravity, spring, total
  d["tip"] = Eigen::MatrixXd(tr.samples.block(0, tr.col_tip(), n, 3));
  d["steps"] = r.stats.steps;
  d["evaluations"] = r.stats.evaluations;
  d["wall_s"] = r.wall_s;
  d["max_balance"] = r.max_balance;
  return make_result("Simulation", d);
}

py::object simulate(const PyModel& p, const SimulateArgs& a) {
  const Model& model = p.model;
  IntegratorOptions io = integrator_options(a.integrator, a.dt, a.rtol, a.atol);
  io.divergence.energy_tolerance = a.energy_tolerance;
  io.validate();
  const Eigen::VectorXd q0 = a.q0 ? *a.q0 : neutral_configuration(model);
  const Eigen::VectorXd qd0 = a.qd0 ? *a.qd0 : Eigen::VectorXd::Zero(model.nv);
  check_configuration(model, q0, "q0");  // nq numbers, unit quaternions
  if (qd0.size() != model.nv)
    throw InputError(fmt::format("qd0 has size {}: expected nv = {}", qd0.size(), model.nv));
  check_positive(a.duration, "duration");
  SimulationOptions so;
  so.duration = a.duration;
  so.sample_rate = a.sample_rate;
  so.validate();
  Inputs inputs;
  if (a.amplitude) inputs.base = std::make_shared<PivotExcitation>(*a.amplitude, a.start, a.width);
  SimulationResult r;
  {
    py::gil_scoped_release release;
    Simulator sim(model, inputs, io);
    r = sim.run(q0, qd0, so);
  }
  if (!r.ok()) r.failure->raise();
  return to_result(r);
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def(
      "simulate",
      [](const PyModel& p, std::optional<Eigen::VectorXd> q0, std::optional<Eigen::VectorXd> qd0, double duration,
         double sample_rate, const std::string& integrator, double dt, double rtol, double atol,
         double energy_tolerance, std::optional<double> amplitude, double start, double width) {
        return simulate(p, {std::move(q0), std::move(qd0), duration, sample_rate, energy_tolerance, integrator, dt,
                            rtol, atol, amplitude, start, width});
      },
      py::arg("model"), py::arg("q0") = py::none(), py::arg("qd0") = py::none(), py::kw_only(),
      py::arg("duration"), py::arg("sample_rate") = SimulationOptions{}.sample_rate, py::arg("integrator") = "semi-implicit-euler",
      py::arg("dt") = 1e-4, py::arg("rtol") = 1e-8, py::arg("atol") = 1e-10, py::arg("energy_tolerance") = 0.05,
      py::arg("amplitude") = py::none(), py::arg("start") = 1.5, py::arg("width") = 0.1,
      R"(Simulate from (q0, qd0) (default: hanging at rest) for `duration` s, as `whip simulate`.

Returns a dict of arrays sampled at `sample_rate` Hz: t (n,), q (n, nq), qd (n, nv),
energies (n, 4: kinetic, gravity, spring, total), tip (n, 3); and steps, evaluations,
wall_s. `amplitude` (with start, width) moves the pivot as eq. 4.1. A divergence
raises whip.NumericalError naming the time.)");
}

}  // namespace whip::python
