// The MuJoCo 2.2 bridge: a Model exported as MJCF (core/io/mjcf.hpp), loaded
// through the C API, and the maps between our joints and MuJoCo's DOFs.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/io/mjcf.hpp"
#include "dynamics/kinematics.hpp"

namespace whip::mujoco {

// "2.2.2": the library's version (mj_versionString).
std::string version();

// A model file as MuJoCo compiles it (the authors' MJCF, say): our joint i is
// its joint joints[i] (MjcfImport::joint_names), the tip a site or a geom.
struct MjcfFile {
  std::string path;
  std::vector<std::string> joints;
  std::string tip;
  bool tip_is_site = true;
};

class MjWhip {
 public:
  // Loads write_mjcf(model, options). With exact_inertia every placeholder
  // inertia is overwritten with the modelled value (0 for a point mass) and
  // mj_setConst recomputes the derived constants. Throws InputError when
  // MuJoCo's compiler rejects the document.
  MjWhip(const Model& model, const MjcfOptions& options, bool exact_inertia = true);
  // The file itself, with contacts disabled (mjDSBL_CONTACT: our engine models
  // none), or with contacts = true as the file has them (the authors' files:
  // collision="all", MuJoCo's default contact parameters).
  explicit MjWhip(const MjcfFile& file, bool contacts = false);

  mjModel* m() { return m_.get(); }
  mjData* d() { return d_.get(); }
  const mjData* d() const { return d_.get(); }
  int nv() const { return nv_; }
  int nq() const { return nq_; }

  void set_state(const VectorRef& q, const VectorRef& qd);  // qpos, qvel; time untouched
  void set_applied(const VectorRef& tau);                   // qfrc_applied
  void get_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  // Our joint i is MuJoCo DOF dof(i); our q entry i is MuJoCo's qpos(i) (a ball joint's
  // quaternion (w, x, y, z) and body rates are MuJoCo's ball qpos and qvel, in order).
  int dof(int i) const { return dof_[static_cast<std::size_t>(i)]; }
  int qpos(int i) const { return qpos_[static_cast<std::size_t>(i)]; }
  // The mass matrix from mj_fullM (after mj_forward), in our joint order.
  void full_mass_matrix(Eigen::MatrixXd& M) const;
  // site_xpos of the tip: the state of the last kinematics pass (mj_step's is the state before the step).
  Eigen::Vector3d tip() const;
  void set_energy_flag(bool on);
  // Empty, or what MuJoCo flagged (bad qpos/qvel/qacc: it then resets the state).
  std::string warnings() const;

 private:
  struct Free {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, Free> m_;
  std::unique_ptr<mjData, Free> d_;
  int nv_ = 0, nq_ = 0;
  int tip_site_ = -1;
  bool tip_is_geom_ = false;
  std::vector<int> dof_, qpos_;
};

}  // namespace whip::mujoco
