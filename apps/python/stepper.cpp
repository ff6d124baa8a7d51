// whip.Simulator: the simulator one step at a time, from Python. Each step is
// one step of h of the chosen integrator (CVODE: an output interval of h),
// through the one checked run loop (integrators/run_loop.hpp), so a divergence
// raises whip.NumericalError as whip.simulate does. The torques are, per step,
// the given tau (held over the step), else the controller's: a Python callable
// controller(t, q, qd) -> tau, evaluated at every dynamics evaluation as the
// C++ controllers are, or the task's impedance controller (whip.ImpedanceController,
// from task.controller(params)), which runs in C++.
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "apps/python/task.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "integrators/inputs.hpp"
#include "integrators/run_loop.hpp"

namespace whip::python {
namespace {

using Vector = Eigen::VectorXd;

// The task's controller at one movement, with its task kept alive.
struct PyImpedance {
  std::shared_ptr<PyTask> task;
  std::unique_ptr<ImpedanceController> controller;
  std::vector<double> breakpoints;  // the movement's start and end (CVODE stops there)
  Vector q0;                        // the task's initial state for the movement
};

std::shared_ptr<PyImpedance> make_impedance(const std::shared_ptr<PyTask>& t, const Vector& params) {
  t->task().check_parameters(params);
  TaskInputs in = t->task().inputs(params);  // InputError at a singular posture
  auto c = std::make_shared<PyImpedance>();
  c->task = t;
  c->controller = std::move(in.controller);
  c->breakpoints = in.inputs.breakpoints;
  c->q0 = in.q0;
  return c;
}

void check_size(const Vector& v, int n, const char* what, const char* size_name) {
  if (v.size() != n) throw InputError(fmt::format("{} has size {}: expected {} = {}", what, v.size(), size_name, n));
  if (!v.allFinite()) throw InputError(fmt::format("{} holds a non-finite value: expected finite numbers", what));
}

class Stepper {
 public:
  Stepper(std::shared_ptr<PyModel> model, py::object controller, const IntegratorOptions& options,
          std::vector<double> breakpoints)
      : model_(std::move(model)), options_(options), tau_(Vector::Zero(model_->model.nv)) {
    const Model& m = model_->model;
    if (py::isinstance<PyImpedance>(controller)) {
      impedance_ = controller.cast<std::shared_ptr<PyImpedance>>();
      const Model& cm = impedance_->task->task().model();
      if (cm.nv != m.nv || cm.summary.arm_dof != m.summary.arm_dof)
        throw InputError(fmt::format("controller: the task's model has {} DOF ({} in the arm), the simulator's {} ({}): "
                                     "expected the task's model (task.model)", cm.nv, cm.summary.arm_dof, m.nv,
                                     m.summary.arm_dof));
      breakpoints.insert(breakpoints.end(), impedance_->breakpoints.begin(), impedance_->breakpoints.end());
    } else if (!controller.is_none()) {
      if (!PyCallable_Check(controller.ptr()))
        throw InputError("controller: expected None, a callable controller(t, q, qd) -> tau or task.controller(params)");
      callback_ = controller;
    }
    Inputs inputs;
    inputs.breakpoints = std::move(breakpoints);
    inputs.torque = [this](double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Vector> tau) {
      torque(t, q, qd, tau);
    };
    integrator_ = make_integrator(m, std::move(inputs), options_);
    loop_ = std::make_unique<RunLoop>(*integrator_, options_.divergence);
  }

  void set_state(const std::optional<Vector>& q, const std::optional<Vector>& qd, double t) {
    const Model& m = model_->model;
    const Vector q0 = q ? *q : (impedance_ ? impedance_->q0 : neutral_configuration(m));
    const Vector qd0 = qd ? *qd : Vector::Zero(m.nv);
    check_configuration(m, q0, "q");
    check_size(qd0, m.nv, "qd", "nv");
    check_finite(t, "t");
    held_ = false;
    start(t, q0, qd0);
  }

  void step(const std::optional<Vector>& tau) {
    ready();
    if (tau) check_size(*tau, model_->model.nv, "tau", "nv");
    const bool held = static_cast<bool>(tau);
    // A torque that jumps between steps is a discontinuity: CVODE restarts there.
    if (!integrator_->fixed_step() && (held != held_ || (held && *tau != tau_)))
      start(integrator_->time(), integrator_->q(), integrator_->qd());
    held_ = held;
    if (held) tau_ = *tau;
    advance(integrator_->time() + options_.dt, false);
  }

  void run(double duration) {
    check_non_negative(duration, "duration");
    ready();
    if (held_ && !integrator_->fixed_step()) start(integrator_->time(), integrator_->q(), integrator_->qd());
    held_ = false;
    check_step_budget(*integrator_, duration);
    advance(integrator_->time() + duration, !callback_);
  }

  py::object state() const {
    py::dict d;
    d["t"] = integrator_->time();
    d["q"] = integrator_->q();
    d["qd"] = integrator_->qd();
    return make_result("State", d);
  }
  py::object stats() const {
    const IntegratorStats s = integrator_->stats();
    py::dict d;
    d["steps"] = s.steps;
    d["evaluations"] = s.evaluations;
    d["max_balance"] = loop_->max_balance();
    return make_result("SimulatorStats", d);
  }
  const Integrator& integrator() const { return *integrator_; }
  const IntegratorOptions& options() const { return options_; }
  const std::shared_ptr<PyModel>& model() const { return model_; }
  py::object controller() const { return impedance_ ? py::cast(impedance_) : callback_; }

 private:
  void start(double t, const Vector& q, const Vector& qd) {
    started_ = true;
    if (!loop_->start(t, q, qd)) loop_->failure().raise();
  }
  void ready() {
    if (!started_) set_state(std::nullopt, std::nullopt, 0.0);
    if (loop_->failed())
      throw InputError(fmt::format("the simulator stopped ({}): set_state() before stepping again",
                                   loop_->failure().message));
  }
  void advance(double t_out, bool release) {
    bool ok = true;
    if (release) {
      py::gil_scoped_release unlocked;
      ok = loop_->advance_to(t_out);
    } else {
      ok = loop_->advance_to(t_out);
    }
    if (error_) {  // the Python controller's exception, raised as itself
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
    if (!ok) loop_->failure().raise();
  }
  // Never throws: it runs inside the integrators (CVODE's C code among them). A
  // failing Python controller gives NaN torques, which stop the step, and its
  // exception is raised when the step returns.
  void torque(double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Vector> tau) {
    if (held_) {
      tau = tau_;
    } else if (impedance_) {
      (*impedance_->controller)(t, q, qd, tau);
    } else if (callback_ && !error_) {
      try {
        const Vector out = callback_(t, Vector(q), Vector(qd)).cast<Vector>();
        check_size(out, model_->model.nv, "controller(t, q, qd)", "nv");
        tau = out;
      } catch (...) {
        error_ = std::current_exception();
        tau.setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    } else if (error_) {
      tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    } else {
      tau.setZero();
    }
  }

  std::shared_ptr<PyModel> model_;
  IntegratorOptions options_;
  std::shared_ptr<PyImpedance> impedance_;
  py::object callback_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<RunLoop> loop_;
  Vector tau_;
  bool held_ = false, started_ = false;
  std::exception_ptr error_;
};

std::unique_ptr<Stepper> make_stepper(const std::shared_ptr<PyModel>& model, const py::object& controller,
                                      const std::string& integrator, double dt, double rtol, double atol,
                                      double energy_tolerance, const std::optional<Vector>& q0,
                                      const std::optional<Vector>& qd0, double t0, std::vector<double> breakpoints,
                                      bool adams = false, bool explicit_damping = false) {
  if (!model) throw InputError("model: expected a whip.Model");
  IntegratorOptions io = integrator_options(integrator, dt, rtol, atol);
  io.divergence.energy_tolerance = energy_tolerance;
  io.adams = adams;                        // the CLI's --adams (CVODE)
  io.explicit_damping = explicit_damping;  // the CLI's --explicit-damping (semi-implicit Euler's ablation)
  io.validate();
  auto s = std::make_unique<Stepper>(model, controller, io, std::move(breakpoints));
  s->set_state(q0, qd0, t0);
  return s;
}

}  // namespace

void bind_stepper(py::module_& m) {
  py::class_<PyImpedance, std::shared_ptr<PyImpedance>>(
      m, "ImpedanceController",
      "The task's arm controller at one movement (eq. 7.1 / 8.1): tau = K (phi - theta) + B (phid - thetad) + tau_G, "
      "only tau_G before t0. Make one with task.controller(params); give it to whip.Simulator.")
      .def(
          "__call__",
          [](PyImpedance& c, double t, const Vector& q, const Vector& qd) -> Vector {
            const Model& model = c.task->task().model();
            check_configuration(model, q, "q");
            check_size(qd, model.nv, "qd", "nv");
            Vector tau(model.nv);
            (*c.controller)(t, q, qd, tau);
            return tau;
          },
          py::arg("t"), py::arg("q"), py::arg("qd"), "The torques (size nv; the whip joints' are 0) at (t, q, qd).")
      .def(
          "zero_torque",
          [](const PyImpedance& c, double t) {
            const ZeroTorqueTrajectory& z = c.controller->trajectory();
            Vector phi(z.dim()), phid(z.dim());
            z.evaluate(t, phi, phid);
            py::dict d;
            d["phi"] = phi;
            d["phid"] = phid;
            return make_result("ZeroTorque", d);
          },
          py::arg("t"), "The zero-torque posture phi(t) and its rate phid(t) (the movement).")
      .def_property_readonly("breakpoints", [](const PyImpedance& c) { return c.breakpoints; },
                             "where the movement starts and ends [s]")
      .def_property_readonly("initial_state", [](const PyImpedance& c) { return c.q0; },
                             "the task's q at t = 0: the arm at phi_i, the whip hanging straight down")
      .def("__repr__", [](const PyImpedance& c) {
        return fmt::format("<whip.ImpedanceController of the {} task, breakpoints {}>",
                           to_string(c.task->task().kind()), py::str(py::cast(c.breakpoints)).cast<std::string>());
      });

  py::class_<Stepper>(m, "Simulator", R"(A simulation one step at a time (as `whip simulate`, any of its integrators).

step(tau) applies tau (size nv) over one step of dt; step() applies the controller's
torques: None (zero), a Python callable controller(t, q, qd) -> tau, called at every
dynamics evaluation, or task.controller(params). A divergence raises whip.NumericalError
(then set_state() starts again); an exception of the controller is raised as itself.)")
      .def(py::init(&make_stepper), py::arg("model"), py::arg("controller") = py::none(), py::kw_only(),
           py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4, py::arg("rtol") = 1e-8,
           py::arg("atol") = 1e-10, py::arg("energy_tolerance") = 0.05, py::arg("q0") = py::none(),
           py::arg("qd0") = py::none(), py::arg("t0") = 0.0, py::arg("breakpoints") = std::vector<double>{},
           py::arg("adams") = false, py::arg("explicit_damping") = false,
           "integrator: semi-implicit-euler, symplectic, rk4 or cvode (adams: CVODE's Adams-Moulton, as --adams; "
           "explicit_damping: the CLI's --explicit-damping ablation); q0 defaults to model.neutral() (the "
           "controller's initial_state for task.controller), qd0 to 0; breakpoints: times where a controller's "
           "torque jumps (CVODE stops there).")
      .def("step", &Stepper::step, py::arg("tau") = py::none(), "One step of dt: tau held over it, else the controller's.")
      .def("run", &Stepper::run, py::arg("duration"),
           "Steps for `duration` s under the controller (no Python per step unless the controller is Python).")
      .def("set_state", &Stepper::set_state, py::arg("q") = py::none(), py::arg("qd") = py::none(),
           py::arg("t") = 0.0, "Starts again from (t, q, qd); q defaults as q0 does, qd to 0. set_state(**state) works.")
      .def_property_readonly("state", &Stepper::state, "a Result with t, q, qd")
      .def_property_readonly("t", [](const Stepper& s) { return s.integrator().time(); })
      .def_property_readonly("q", [](const Stepper& s) -> Vector { return s.integrator().q(); })
      .def_property_readonly("qd", [](const Stepper& s) -> Vector { return s.integrator().qd(); })
      .def_property_readonly("dt", [](const Stepper& s) { return s.options().dt; })
      .def_property_readonly("integrator", [](const Stepper& s) { return std::string(to_string(s.options().kind)); })
      .def_property_readonly("model", &Stepper::model)
      .def_property_readonly("controller", &Stepper::controller)
      .def_property_readonly("stats", &Stepper::stats, "steps, evaluations (since the last set_state), max_balance")
      .def("__repr__", [](const Stepper& s) {
        return fmt::format("<whip.Simulator {} at dt = {:g}, t = {:.6g} s, {} DOF>", to_string(s.options().kind),
                           s.options().dt, s.integrator().time(), s.model()->model.nv);
      });

  auto task = m.attr("Task");
  task.attr("controller") = py::cpp_function(&make_impedance, py::is_method(task), py::arg("params"),
                                             "The arm's impedance controller for the movement `params`.");
  task.attr("simulator") = py::cpp_function(
      [](const std::shared_ptr<PyTask>& t, const Vector& params, std::optional<std::string> integrator,
         std::optional<double> dt) {
        const IntegratorOptions& io = t->task().options().integrator;
        auto s = make_stepper(t->model, py::cast(make_impedance(t, params)),
                              integrator ? *integrator : std::string(to_string(io.kind)), dt ? *dt : io.dt, io.rtol,
                              io.atol, io.divergence.energy_tolerance, std::nullopt, std::nullopt, 0.0, {}, io.adams,
                              io.explicit_damping);
        return s;
      },
      py::is_method(task), py::arg("params"), py::arg("integrator") = py::none(), py::arg("dt") = py::none(),
      "A Simulator of the task's model under task.controller(params), at the task's initial state (t = 0); "
      "the task's integrator and dt unless given. Stepping it duration/dt times is task.evaluate's run.");
  task.attr("model") = py::module_::import("builtins").attr("property")(
      py::cpp_function([](const PyTask& t) { return t.model; }, py::is_method(task)));
}

}  // namespace whip::python
