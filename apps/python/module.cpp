// PYBIND11_MODULE(_whip), the extension of the package `whip` (whip/__init__.py
// re-exports it): the error mapping and the pieces (result.cpp, model.cpp,
// bodies.cpp, dynamics.cpp, simulate.cpp, task.cpp, stepper.cpp, studies.cpp,
// identification.cpp).
//   whip::InputError     -> ValueError (the message names the quantity)
//   whip::NumericalError -> whip.NumericalError (a RuntimeError)
//   whip::IoError        -> OSError
#include "apps/python/module.hpp"

#include "core/error.hpp"
#include "core/io/provenance.hpp"

namespace whip::python {

IntegratorOptions integrator_options(const std::string& kind, double dt, double rtol, double atol) {
  IntegratorOptions o;
  o.kind = parse_integrator(kind);
  o.dt = dt;
  o.rtol = rtol;
  o.atol = atol;
  o.validate();
  return o;
}

}  // namespace whip::python

PYBIND11_MODULE(_whip, m) {
  namespace py = pybind11;
  using namespace whip::python;
  m.doc() = "whip: multibody simulation of a human arm holding a whip (C++17, O(n) dynamics)";
  static py::exception<whip::NumericalError> numerical(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const whip::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const whip::NumericalError& e) {
      numerical(e.what());
    } catch (const whip::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.attr("__version__") = whip::whip_version();
  bind_result(m);
  bind_model(m);
  bind_bodies(m);
  bind_dynamics(m);
  bind_simulate(m);
  bind_task(m);
  bind_stepper(m);
  bind_studies(m);
  bind_identification(m);
}
