// The Python module `whip` (pybind11): what the pieces share.
#pragma once
#include <memory>
#include <string>

#include <Eigen/Core>
#include <pybind11/pybind11.h>

#include "core/data.hpp"
#include "core/model.hpp"
#include "core/presets.hpp"
#include "core/io/provenance.hpp"
#include "integrators/integrator.hpp"

namespace whip::python {

namespace py = pybind11;

// A model as Python holds it: the configuration it was built from (what the
// task needs), the immutable Model and one scratch Data for the short calls
// (forward, inverse, ...), which keep the GIL and so never share it.
struct PyModel {
  explicit PyModel(ModelConfig c) : config(std::move(c)), model(config.build()), data(model) {}
  ModelConfig config;
  Model model;
  Data data;
};

// "semi-implicit-euler", ... with the step and tolerances; InputError names a bad one.
IntegratorOptions integrator_options(const std::string& kind, double dt, double rtol, double atol);

// A state argument (q, qd, qdd, tau) of finite numbers |x| <= 1e9, or InputError (ValueError) naming the
// argument, the entry and the value: bad input never comes back as a NaN array.
void check_state_values(const Eigen::VectorXd& v, const char* what);

// A whip.Result (result.cpp) named `kind` holding `items`, in their order.
py::object make_result(const std::string& kind, py::dict items);

// A Result of the library's own serialisation (its to_json) of a result, and
// the same items as a dict (to add what only Python has, e.g. numpy columns).
// One converter for every result: objects as dicts, arrays of numbers as numpy
// arrays (integers as lists), NaN as NaN.
py::object json_result(const std::string& kind, const nlohmann::json& j);
py::dict json_items(const nlohmann::json& j);
// The provenance of a result (core/io/provenance.hpp), as the CLI's JSON gives it.
py::object provenance_result(const Provenance& p);

void bind_result(py::module_& m);
void bind_model(py::module_& m);
void bind_bodies(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_simulate(py::module_& m);
void bind_stepper(py::module_& m);
void bind_task(py::module_& m);
void bind_studies(py::module_& m);
void bind_identification(py::module_& m);

}  // namespace whip::python
