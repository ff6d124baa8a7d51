// whip.forward (ABA), inverse (RNEA), mass_matrix (CRBA), energy, tip_position
// and modes on numpy arrays. Sizes are checked by the passes (ValueError naming
// the argument: "aba: q has size 3: expected model.nq = 2"); q has nq numbers,
// qd, qdd and tau nv.
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "core/error.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/linearization.hpp"
#include "dynamics/rnea.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::python {
namespace {

using Vector = Eigen::VectorXd;

Vector zeros_if_none(const std::optional<Vector>& v, const Model& model) {
  return v ? *v : Vector::Zero(model.nv);
}

}  // namespace

void check_state_values(const Vector& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(std::abs(v[i]) <= 1e9))
      throw InputError(fmt::format("{} holds {} at entry {}: expected finite numbers |x| <= 1e9", what, v[i], i + 1));
}

namespace {

Vector forward(PyModel& p, const Vector& q, const Vector& qd, const std::optional<Vector>& tau) {
  const Vector t = zeros_if_none(tau, p.model);
  check_state_values(q, "q");
  check_state_values(qd, "qd");
  check_state_values(t, "tau");
  if (aba(p.model, p.data, q, qd, t) != Status::ok) {
    const int j = p.data.singular_joint;
    throw NumericalError(fmt::format("forward: singular articulated inertia at joint '{}'",
                                     j >= 0 ? p.model.joint_names[static_cast<std::size_t>(j)] : "?"));
  }
  return p.data.qdd;
}

// The modes as columns: each number of a mode's JSON (optimize/signal/signal_json.hpp, the keys of `whip modes
// --json`) as one numpy array over the modes, an undamped decay time (null there) as inf; the shapes as rows.
py::object modes(const PyModel& p) {
  ModalAnalysis modal;
  {
    py::gil_scoped_release release;
    modal = modal_analysis(linearize_engine(p.model));  // LinearizationError is a NumericalError
  }
  const auto n = static_cast<Eigen::Index>(modal.modes.size());
  std::map<std::string, Vector> columns;
  const nlohmann::json keys = to_json(Mode{});  // named: items() refers to it
  for (const auto& [key, value] : keys.items())
    if (value.is_number() || value.is_null()) columns[key] = Vector(n);
  Eigen::MatrixXd shapes(n, p.model.nv);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mode& mode = modal.modes[static_cast<std::size_t>(i)];
    const nlohmann::json j = to_json(mode);
    for (auto& [key, column] : columns)
      column[i] = j.at(key).is_null() ? std::numeric_limits<double>::infinity() : j.at(key).get<double>();
    shapes.row(i) = mode.shape.transpose();
  }
  py::dict d;
  for (const auto& [key, column] : columns) d[py::str(key)] = column;
  d["shapes"] = shapes;       // one row per mode, largest entry 1
  d["real_eigenvalues"] = modal.real_eigenvalues;
  d["undamped"] = modal.undamped;
  return make_result("Modes", d);
}

}  // namespace

void bind_dynamics(py::module_& m) {
  m.def("forward", &forward, py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("tau") = py::none(),
        "Forward dynamics (ABA): qdd = M^-1 (tau - K q - B qd - h(q, qd)); tau defaults to zeros.");
  m.def(
      "inverse",
      [](PyModel& p, const Vector& q, const Vector& qd, const Vector& qdd) -> Vector {
        check_state_values(q, "q");
        check_state_values(qd, "qd");
        check_state_values(qdd, "qdd");
        return rnea(p.model, p.data, q, qd, qdd);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      "Inverse dynamics (RNEA): tau = M qdd + h(q, qd) + K q + B qd.");
  m.def(
      "mass_matrix",
      [](PyModel& p, const Vector& q) -> Eigen::MatrixXd {
        check_state_values(q, "q");
        return crba(p.model, p.data, q);
      },
      py::arg("model"), py::arg("q"), "The joint-space mass matrix M(q) (CRBA).");
  m.def(
      "energy",
      [](PyModel& p, const Vector& q, const Vector& qd) {
        check_state_values(q, "q");
        check_state_values(qd, "qd");
        const Energy e = whip::energy(p.model, p.data, q, qd);
        py::dict d;
        d["kinetic"] = e.kinetic;
        d["gravity"] = e.gravity;
        d["spring"] = e.spring;
        d["total"] = e.total();
        return make_result("Energy", d);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"),
      "Energies [J]: kinetic, gravity (sum m g z, z = 0 at the pivot), spring, total.");
  m.def(
      "tip_position",
      [](PyModel& p, const Vector& q) -> Vector {
        if (q.size() != p.model.nq)
          throw InputError(fmt::format("tip_position: q has size {}: expected nq = {}", q.size(), p.model.nq));
        check_state_values(q, "q");
        check_configuration(p.model, q, "q");  // a zero quaternion is no rotation
        forward_kinematics(p.model, p.data, q);
        return tip_position(p.model, p.data);
      },
      py::arg("model"), py::arg("q"), "The whip tip's position in the world [m].");
  m.def("modes", &modes, py::arg("model"),
        "The linear modes about the hanging rest state (ch. 5): frequency_hz, decay_time_s, damping_ratio, "
        "shapes, real_eigenvalues.");
}

}  // namespace whip::python
