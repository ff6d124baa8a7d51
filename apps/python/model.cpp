// whip.Model: from a preset, a model file or parameters.
#include <optional>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "core/error.hpp"
#include "core/io/model_file.hpp"
#include "dynamics/configuration.hpp"

namespace whip::python {
namespace {

// A per-node value: one number for all N nodes, or a list of N.
using PerNode = std::variant<double, std::vector<double>>;

std::vector<double> per_node(const PerNode& v, int nodes, const char* name) {
  if (const double* x = std::get_if<double>(&v)) return std::vector<double>(static_cast<std::size_t>(nodes), *x);
  const auto& list = std::get<std::vector<double>>(v);
  if (static_cast<int>(list.size()) != nodes)
    throw InputError(fmt::format("{} has {} values: expected one number or {} (one per node)", name, list.size(),
                                 nodes));
  return list;
}

// The arm and, for a spatial whip, the node spheres and joints (as the CLI's
// --arm, --spatial, --node-radius, --node-joint; direction implies spatial).
ModelConfig with_arm(ModelConfig c, const std::string& arm, bool spatial, std::optional<double> node_radius,
                     const std::string& node_joint, const std::string& shoulder) {
  c.arm = parse_arm_kind(arm);
  c.arm_spec.shoulder = parse_shoulder(shoulder);  // build_model refuses ball without the spatial arm
  c.whip.node_joint = parse_node_joint(node_joint);
  if (c.whip.node_joint == NodeJoint::direction) spatial = true;
  if (spatial || c.arm == ArmKind::spatial) {
    if (!c.whip.spatial && !node_radius && c.whip.node_radius == 0.0) c.whip.node_radius = default_spatial_node_radius;
    c.whip.spatial = true;
  }
  if (node_radius) c.whip.node_radius = *node_radius;
  c.whip.validate();
  return c;
}

ModelConfig from_parameters(int nodes, const PerNode& length, const PerNode& mass, const PerNode& stiffness,
                            const PerNode& damping) {
  if (nodes < 1 || nodes > max_whip_nodes)
    throw InputError(fmt::format("nodes {}: expected 1 <= N <= {}", nodes, max_whip_nodes));
  ModelConfig c;
  c.whip.length = per_node(length, nodes, "length");
  c.whip.mass = per_node(mass, nodes, "mass");
  c.whip.stiffness = per_node(stiffness, nodes, "stiffness");
  c.whip.damping = per_node(damping, nodes, "damping");
  c.description = fmt::format("parameters: N = {}", nodes);
  return c;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<PyModel, std::shared_ptr<PyModel>>(m, "Model", R"(An immutable multibody model: a whip on a fixed pivot or in a hand.

Make one with Model.preset, Model.from_file or Model.from_parameters.)")
      .def_static(
          "preset",
          [](const std::string& name, const std::string& arm, bool spatial, std::optional<double> node_radius,
             const std::string& node_joint, const std::string& shoulder) {
            ModelConfig c = preset(name);
            c.description = fmt::format("preset '{}': {}", name, c.description);
            return std::make_shared<PyModel>(with_arm(std::move(c), arm, spatial, node_radius, node_joint, shoulder));
          },
          py::arg("name"), py::arg("arm") = "none", py::arg("spatial") = false, py::arg("node_radius") = py::none(),
          py::arg("node_joint") = "hinge2", py::arg("shoulder") = "angles",
          "A preset whip ('short', 'medium', 'long', 'fitted'); arm 'none' (fixed pivot), 'planar' or 'spatial'; "
          "node_joint 'hinge2' or 'direction' (a spatial whip of quaternion nodes); shoulder 'angles' (J1-J3) or "
          "'ball' (a unit quaternion, spatial arm only).")
      .def_static(
          "from_file",
          [](const std::string& path, std::optional<int> arm_joints, bool strict) {
            LoadedModel loaded = load_model(path, ModelFileOptions{arm_joints, strict});
            const std::string prefix = "warning: ";  // the CLI's form; Python names the category itself
            const std::string w = loaded.warning.rfind(prefix, 0) == 0 ? loaded.warning.substr(prefix.size()) : loaded.warning;
            if (!w.empty() && PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0)
              throw py::error_already_set();  // warnings turned into errors
            return std::make_shared<PyModel>(std::move(loaded.config));
          },
          py::arg("path"), py::arg("arm_joints") = py::none(), py::arg("strict") = false,
          "A JSON model file or an MJCF file (told apart by the content, as the CLI's --model). MJCF only: "
          "arm_joints, the hinges before the whip (default: those of bodies named like an arm); strict, dropped "
          "contacts are an error instead of a UserWarning.")
      .def_static(
          "from_parameters",
          [](int nodes, const PerNode& length, const PerNode& mass, const PerNode& stiffness, const PerNode& damping,
             const std::string& arm, bool spatial, std::optional<double> node_radius, const std::string& node_joint,
             const std::string& shoulder) {
            return std::make_shared<PyModel>(with_arm(from_parameters(nodes, length, mass, stiffness, damping), arm,
                                                      spatial, node_radius, node_joint, shoulder));
          },
          py::arg("nodes"), py::arg("length"), py::arg("mass"), py::arg("stiffness") = 0.0, py::arg("damping") = 0.0,
          py::arg("arm") = "none", py::arg("spatial") = false, py::arg("node_radius") = py::none(),
          py::arg("node_joint") = "hinge2", py::arg("shoulder") = "angles",
          "An N-node whip: each of length [m], mass [kg], stiffness [N m/rad], damping [N m s/rad] is one number "
          "or a list of N.")
      .def_property_readonly("nv", [](const PyModel& p) { return p.model.nv; }, "degrees of freedom")
      .def_property_readonly(
          "nq", [](const PyModel& p) { return p.model.nq; },
          "configuration numbers: nv, plus 2 per direction node (a quaternion for its 2 rates)")
      .def_property_readonly("node_joint", [](const PyModel& p) { return std::string(to_string(p.config.whip.node_joint)); })
      .def_property_readonly("shoulder", [](const PyModel& p) { return std::string(to_string(p.config.arm_spec.shoulder)); })
      .def_property_readonly("configuration_names", [](const PyModel& p) { return configuration_names(p.model); },
                             "names of the q entries: q<k>, or quat<n>_w .. quat<n>_z for direction node n")
      .def(
          "neutral", [](const PyModel& p) -> Eigen::VectorXd { return neutral_configuration(p.model); },
          "The rest configuration (size nq): hinges at 0, direction nodes at the unit quaternion (1, 0, 0, 0).")
      .def_property_readonly("joint_names", [](const PyModel& p) { return p.model.joint_names; })
      .def_property_readonly("arm_dof", [](const PyModel& p) { return p.model.summary.arm_dof; })
      .def_property_readonly("whip_nodes", [](const PyModel& p) { return p.model.summary.whip_nodes; })
      .def_property_readonly("spatial", [](const PyModel& p) { return p.model.summary.spatial_whip; })
      .def_property_readonly("arm", [](const PyModel& p) { return std::string(to_string(p.config.arm)); })
      .def_property_readonly("description", [](const PyModel& p) { return p.config.description; })
      .def_property_readonly("whip_length", [](const PyModel& p) { return p.config.whip.total_length(); })
      .def_property_readonly("whip_mass", [](const PyModel& p) { return p.config.whip.total_mass(); })
      .def("__repr__", [](const PyModel& p) {
        return fmt::format("<whip.Model {} DOF, arm {}, {} nodes: {}>", p.model.nv, to_string(p.config.arm),
                           p.model.summary.whip_nodes, p.config.description);
      });
  m.def("presets", &preset_names, "The preset names.");
}

}  // namespace whip::python
