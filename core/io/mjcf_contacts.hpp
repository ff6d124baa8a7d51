// The contact description of an MJCF file (issue 39, docs/contacts.md): its
// sphere, capsule and cylinder geoms (a cylinder collides as the capsule of
// its radius and length: MuJoCo's own cylinder test is an approximate MPR),
// <exclude>, contype/conaffinity and the option's timestep and impratio, on
// the bodies of the imported model. A setting that would change the contact
// but is not modelled (another condim, friction, solref, solimp, margin, gap,
// priority, solmix, an elliptic cone, a <pair>, a box) is one InputError
// naming the file, line and element.
#pragma once
#include <memory>
#include <string>

#include "core/contact_geometry.hpp"
#include "core/io/mjcf_import.hpp"

namespace whip {

// `import` is the file's import (load_mjcf_file / import_mjcf) and `model` its
// built model. The result is finalized. has_contacts false: the file switches
// contacts off (<flag contact="disable">) or has no colliding geom.
struct MjcfContacts {
  ContactModel contacts;
  bool has_contacts = false;
};
MjcfContacts mjcf_contacts(const std::string& xml, const std::string& source, const MjcfImport& import,
                           const Model& model);
MjcfContacts load_mjcf_contacts(const std::string& path, const MjcfImport& import, const Model& model);

// A task's contacts (the `contacts` setting on): an MJCF model file's own
// geoms (none when the file switches contacts off), else the authors' planar
// geometry (WhipGeometry) with the model's node radius (their 0.02 m when the
// nodes are points) and a target sphere at `target`. `model` is built from `model_file` when one is given.
std::shared_ptr<const ContactModel> task_contact_model(const Model& model, const std::string& model_file,
                                                       const Vec3& target);

}  // namespace whip
