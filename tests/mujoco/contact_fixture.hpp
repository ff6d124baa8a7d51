// The authors' planar files with every cylinder written as a capsule (MuJoCo
// collides cylinders by MPR, an approximation; issue 39), loaded twice: by our
// importer with its native contact model, and by MuJoCo 2.2.2 as it is.
#pragma once
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <unistd.h>

#include "apps/mujoco/mj_whip.hpp"
#include "core/io/mjcf_contacts.hpp"
#include "core/io/mjcf_import.hpp"
#include "optimize/whip_task.hpp"

namespace whip::test {

struct CapsuleFile {
  explicit CapsuleFile(const std::string& name) {
    std::ifstream in(std::string(WHIP_TEST_DATA_DIR) + "/" + name);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string xml = ss.str();
    for (std::size_t at = xml.find("type=\"cylinder\""); at != std::string::npos; at = xml.find("type=\"cylinder\"", at))
      xml.replace(at, 15, "type=\"capsule\"");
    path = "/tmp/whip_contact_" + std::to_string(::getpid()) + "_" + name;
    std::ofstream(path) << xml;
    import = import_mjcf(xml, path);
    model = import.config.build();
    contacts = std::make_shared<const ContactModel>(mjcf_contacts(xml, path, import, model).contacts);
    file = mujoco::MjcfFile{path, import.joint_names, import.tree.tip_name, import.tree.tip_is_site};
  }
  ~CapsuleFile() { std::remove(path.c_str()); }
  CapsuleFile(const CapsuleFile&) = delete;
  CapsuleFile& operator=(const CapsuleFile&) = delete;

  // The task of the file (its target, eq. 7.2's gains), with native contacts when `contacts`.
  TaskOptions task_options(bool with_contacts) const {
    TaskOptions o;
    o.target = *import.config.target;
    o.gains = ImpedanceGains::planar();
    if (with_contacts) o.contacts = contacts;
    return o;
  }

  std::string path;
  MjcfImport import;
  Model model;
  std::shared_ptr<const ContactModel> contacts;
  mujoco::MjcfFile file;
};

// MuJoCo's solver run to convergence (the acceptance's reference setting).
inline void converge_solver(mujoco::MjWhip& mj) {
  mj.m()->opt.tolerance = 1e-12;
  mj.m()->opt.iterations = 1000;
}

}  // namespace whip::test
