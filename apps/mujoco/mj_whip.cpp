#include "apps/mujoco/mj_whip.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip::mujoco {
namespace {

// MuJoCo's default error handler exits the process; ours throws instead.
void throw_error(const char* message) { throw std::runtime_error(fmt::format("MuJoCo: {}", message)); }
void ignore_warning(const char*) {}  // counted in mjData.warning, reported by warnings()

mjModel* load(const std::string& xml) {
  mju_user_error = throw_error;
  mju_user_warning = ignore_warning;
  auto vfs = std::make_unique<mjVFS>();  // about 1 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "whip.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the in-memory MJCF file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw InputError(fmt::format("MuJoCo {} rejected the exported model: {}", mj_versionString(), error));
  return m;
}

mjModel* load_file(const std::string& path) {
  mju_user_error = throw_error;
  mju_user_warning = ignore_warning;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) throw InputError(fmt::format("MuJoCo {} rejected '{}': {}", mj_versionString(), path, error));
  return m;
}

int id_of(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(fmt::format("MuJoCo model has no '{}'", name));
  return id;
}

}  // namespace

std::string version() { return mj_versionString(); }

MjWhip::MjWhip(const Model& model, const MjcfOptions& options, bool exact_inertia)
    : m_(load(write_mjcf(model, options))), nv_(model.nv), nq_(model.nq) {
  d_.reset(mj_makeData(m_.get()));
  mjModel* m = m_.get();
  const int joints = model.nv - 2 * model.ball_joints;  // a ball joint: three of our bodies, one MuJoCo joint
  if (m->nv != model.nv || m->nq != model.nq || m->njnt != joints)
    throw std::runtime_error(fmt::format("MuJoCo model has {} DOF, nq = {} and {} joints: expected {}, {} and {}", m->nv,
                                         m->nq, m->njnt, model.nv, model.nq, joints));
  qpos_.assign(static_cast<std::size_t>(model.nq), 0);
  for (int i = 0; i < model.nv; ++i) {
    const Joint& jt = model.joint[static_cast<std::size_t>(i)];
    const int j = id_of(m, mjOBJ_JOINT, mjcf_joint_name(model, i));
    const bool ball = jt.kind >= JointKind::ball_first;
    if (m->jnt_type[j] != (ball ? mjJNT_BALL : mjJNT_HINGE))
      throw std::runtime_error(fmt::format("MuJoCo joint '{}' is not a {}", mjcf_joint_name(model, i),
                                           ball ? "ball" : "hinge"));
    const int part = ball ? static_cast<int>(jt.kind) - static_cast<int>(JointKind::ball_first) : 0;  // body rate x, y, z of a ball joint
    dof_.push_back(m->jnt_dofadr[j] + part);
    for (int k = 0; k < jt.nq; ++k) qpos_[static_cast<std::size_t>(jt.iq + k)] = m->jnt_qposadr[j] + k;
  }
  tip_site_ = id_of(m, mjOBJ_SITE, "tip");
  for (const MjcfBody& mb : mjcf_bodies(model)) {
    const int b = id_of(m, mjOBJ_BODY, mb.name);
    const Inertia& I = model.inertia[mb.body()];
    if (m->body_mass[b] != I.mass || Vec3::Map(m->body_ipos + 3 * b) != I.com)
      throw std::runtime_error(fmt::format("MuJoCo body '{}' has another mass or COM than ours", mb.name));
    for (int k = 0; exact_inertia && k < 3; ++k)
      if (mjcf_inertia_is_placeholder(model, mb.body(), k)) m->body_inertia[3 * b + k] = I.inertia_com(k, k);
  }
  if (exact_inertia) mj_setConst(m, d_.get());
}

MjWhip::MjWhip(const MjcfFile& file, bool contacts)
    : m_(load_file(file.path)), nv_(static_cast<int>(file.joints.size())), nq_(nv_) {
  mjModel* m = m_.get();
  if (!contacts) m->opt.disableflags |= mjDSBL_CONTACT;
  d_.reset(mj_makeData(m));
  if (m->nv != nv_ || m->njnt != nv_)
    throw std::runtime_error(fmt::format("MuJoCo model '{}' has {} DOF: expected {}", file.path, m->nv, nv_));
  for (const std::string& name : file.joints) {
    const int j = id_of(m, mjOBJ_JOINT, name);
    if (m->jnt_type[j] != mjJNT_HINGE) throw std::runtime_error("MuJoCo joint is not a hinge");
    dof_.push_back(m->jnt_dofadr[j]);
    qpos_.push_back(m->jnt_qposadr[j]);
  }
  tip_is_geom_ = !file.tip_is_site;
  tip_site_ = id_of(m, file.tip_is_site ? mjOBJ_SITE : mjOBJ_GEOM, file.tip);
}

void MjWhip::set_state(const VectorRef& q, const VectorRef& qd) {
  for (int i = 0; i < nq_; ++i) d_->qpos[qpos_[static_cast<std::size_t>(i)]] = q[i];
  for (int i = 0; i < nv_; ++i) d_->qvel[dof_[static_cast<std::size_t>(i)]] = qd[i];
}

void MjWhip::set_applied(const VectorRef& tau) {
  for (int i = 0; i < nv_; ++i) d_->qfrc_applied[dof_[static_cast<std::size_t>(i)]] = tau[i];
}

void MjWhip::get_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  q.resize(nq_);
  qd.resize(nv_);
  for (int i = 0; i < nq_; ++i) q[i] = d_->qpos[qpos_[static_cast<std::size_t>(i)]];
  for (int i = 0; i < nv_; ++i) qd[i] = d_->qvel[dof_[static_cast<std::size_t>(i)]];
}

void MjWhip::full_mass_matrix(Eigen::MatrixXd& M) const {
  std::vector<mjtNum> dense(static_cast<std::size_t>(nv_ * nv_));
  mj_fullM(m_.get(), dense.data(), d_->qM);
  M.resize(nv_, nv_);
  for (int i = 0; i < nv_; ++i)
    for (int j = 0; j < nv_; ++j) M(i, j) = dense[static_cast<std::size_t>(dof(i) * nv_ + dof(j))];
}

Eigen::Vector3d MjWhip::tip() const {
  return Eigen::Vector3d::Map((tip_is_geom_ ? d_->geom_xpos : d_->site_xpos) + 3 * tip_site_);
}

void MjWhip::set_energy_flag(bool on) {
  if (on)
    m_->opt.enableflags |= mjENBL_ENERGY;
  else
    m_->opt.enableflags &= ~mjENBL_ENERGY;
}

std::string MjWhip::warnings() const {
  std::string out;
  const char* names[] = {"bad qpos", "bad qvel", "bad qacc"};
  const int kinds[] = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};
  for (int k = 0; k < 3; ++k)
    if (d_->warning[kinds[k]].number > 0)
      out += fmt::format("{}{} ({} times, at t = {})", out.empty() ? "" : ", ", names[k], d_->warning[kinds[k]].number,
                         d_->time);
  return out;
}

}  // namespace whip::mujoco
