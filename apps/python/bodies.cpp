// Bodies and Jacobians for a model and a state: every body's pose and
// velocity (whip.bodies), a point's position and its translational Jacobian
// (whip.point_position, whip.point_jacobian), and the model's bodies as
// properties of whip.Model (names, parents, masses, centres of mass, the tip).
// Body i is the body of joint i (model.body_names = model.joint_names).
#include <optional>
#include <string>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "core/error.hpp"
#include "dynamics/jacobian.hpp"
#include "dynamics/kinematics.hpp"

namespace whip::python {
namespace {

using Vector = Eigen::VectorXd;
using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A body by index (negative from the end, as Python) or by its joint's name.
int body_index(const Model& model, const py::object& body) {
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    for (int i = 0; i < model.nv; ++i)
      if (model.joint_names[static_cast<std::size_t>(i)] == name) return i;
    throw InputError(fmt::format("body '{}': no body of that name (model.body_names lists them)", name));
  }
  int i = body.cast<int>();
  if (i < 0) i += model.nv;
  if (i < 0 || i >= model.nv)
    throw InputError(fmt::format("body {}: expected an index in [{}, {}) or a name", body.cast<int>(), -model.nv,
                                 model.nv));
  return i;
}

void kinematics(PyModel& p, const Vector& q, const char* what) {
  if (q.size() != p.model.nq)
    throw InputError(fmt::format("{}: q has size {}: expected nq = {}", what, q.size(), p.model.nq));
  forward_kinematics(p.model, p.data, q);
}

Vec3 local_point(const std::optional<Vec3>& local) { return local ? *local : Vec3::Zero(); }

py::object bodies(PyModel& p, const Vector& q, const std::optional<Vector>& qd) {
  const Model& model = p.model;
  kinematics(p, q, "bodies");
  const auto n = static_cast<py::ssize_t>(model.nv);
  Rows3 position(n, 3), com(n, 3);
  py::array_t<double> rotation({n, py::ssize_t{3}, py::ssize_t{3}});
  auto r = rotation.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(i);
    position.row(i) = p.data.world_position[b].transpose();
    com.row(i) = body_point(p.data, static_cast<int>(i), model.inertia[b].com).transpose();
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) r(i, a, c) = p.data.world_rotation[b](a, c);
  }
  py::dict d;
  d["names"] = model.joint_names;
  d["position"] = position;  // body origins (the joints) in the world [m]
  d["rotation"] = rotation;  // body -> world
  d["com"] = com;            // centres of mass in the world [m]
  if (qd) {
    if (qd->size() != model.nv)
      throw InputError(fmt::format("bodies: qd has size {}: expected nv = {}", qd->size(), model.nv));
    body_velocities(model, p.data, *qd);
    Rows3 omega(n, 3), velocity(n, 3), com_velocity(n, 3);
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto b = static_cast<std::size_t>(i);
      const Motion& v = p.data.v[b];  // [omega; v_origin], body frame
      const Mat3& R = p.data.world_rotation[b];
      omega.row(i) = (R * v.head<3>()).transpose();
      velocity.row(i) = (R * v.tail<3>()).transpose();
      com_velocity.row(i) = (R * (v.tail<3>() + v.head<3>().cross(model.inertia[b].com))).transpose();
    }
    d["angular_velocity"] = omega;  // in the world [rad/s]
    d["velocity"] = velocity;       // of the body origins, in the world [m/s]
    d["com_velocity"] = com_velocity;
  }
  return make_result("Bodies", d);
}

template <class F>
void model_property(py::class_<PyModel, std::shared_ptr<PyModel>>& cls, const char* name, F&& getter, const char* doc) {
  cls.def_property_readonly(name, std::forward<F>(getter), doc);
}

}  // namespace

void bind_bodies(py::module_& m) {
  auto cls = py::reinterpret_borrow<py::class_<PyModel, std::shared_ptr<PyModel>>>(m.attr("Model"));
  model_property(cls, "body_names", [](const PyModel& p) { return p.model.joint_names; },
                 "body i is the body of joint i: the joint names");
  model_property(cls, "parent", [](const PyModel& p) { return p.model.parent; }, "each body's parent (-1: the world)");
  model_property(cls, "body_mass", [](const PyModel& p) {
    Vector mass(p.model.nv);
    for (int i = 0; i < p.model.nv; ++i) mass[i] = p.model.inertia[static_cast<std::size_t>(i)].mass;
    return mass;
  }, "each body's mass [kg]");
  model_property(cls, "body_com", [](const PyModel& p) {
    Rows3 com(p.model.nv, 3);
    for (int i = 0; i < p.model.nv; ++i) com.row(i) = p.model.inertia[static_cast<std::size_t>(i)].com.transpose();
    return com;
  }, "each body's centre of mass in its own frame [m] (nv x 3)");
  model_property(cls, "tip_body", [](const PyModel& p) { return p.model.tip_body; }, "the body of the whip tip");
  model_property(cls, "tip_offset", [](const PyModel& p) { return Vector(p.model.tip_offset); },
                 "the tip in tip_body's frame [m]");
  model_property(cls, "arm_bodies", [](const PyModel& p) { return p.model.summary.arm_bodies; },
                 "the upper arm, forearm (and hand) bodies; empty without an arm");
  model_property(cls, "node_bodies", [](const PyModel& p) { return p.model.summary.node_bodies; },
                 "the body carrying each node mass, proximal first");
  model_property(cls, "hand_offset", [](const PyModel& p) { return Vector(p.model.summary.hand_offset); },
                 "the handle in the last arm body's frame [m]");
  model_property(cls, "gravity", [](const PyModel& p) { return Vector(p.model.gravity); }, "[m/s^2]");
  model_property(cls, "stiffness", [](const PyModel& p) { return p.model.stiffness; }, "each joint's k [N m/rad]");
  model_property(cls, "damping", [](const PyModel& p) { return p.model.damping; }, "each joint's b [N m s/rad]");

  m.def("bodies", &bodies, py::arg("model"), py::arg("q"), py::arg("qd") = py::none(),
        "Every body at q (and qd): a Result with names, position (nv x 3, the body origins in the world), rotation "
        "(nv x 3 x 3, body to world), com (nv x 3); with qd also angular_velocity, velocity (of the origins) and "
        "com_velocity (nv x 3, in the world). The pivot is at rest.");
  m.def(
      "point_position",
      [](PyModel& p, const Vector& q, const py::object& body, const std::optional<Vec3>& local) -> Vector {
        kinematics(p, q, "point_position");
        return body_point(p.data, body_index(p.model, body), local_point(local));
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("local") = py::none(),
      "The world position [m] of `local` (default: the origin) in `body` (index or name) at q.");
  m.def(
      "point_jacobian",
      [](PyModel& p, const Vector& q, const py::object& body, const std::optional<Vec3>& local) -> Eigen::MatrixXd {
        kinematics(p, q, "point_jacobian");
        PointJacobian J = PointJacobian::Zero(3, p.model.nv);
        point_jacobian(p.model, p.data, body_index(p.model, body), local_point(local), J);
        return J;
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("local") = py::none(),
      "The translational Jacobian (3 x nv) of `local` in `body` at q: its world velocity is J @ qd. Columns of "
      "joints that do not move the body are 0. For hinge models J = d point / d q.");
}

}  // namespace whip::python
