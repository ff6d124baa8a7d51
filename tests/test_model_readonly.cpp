// A Model cannot go stale: its fields are read-only after build() (checked at
// compile time), and a changed tree goes through ModelBuilder, whose build()
// derives every constant again (derive_constants).
#include <type_traits>
#include <utility>

#include <catch2/catch.hpp>

#include "core/builders.hpp"
#include "core/model_builder.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"

using namespace whip;

namespace {

template <class Field, class Value>
constexpr bool writable = std::is_assignable_v<Field, Value>;

#define WHIP_READ_ONLY(field, value)                                                                       \
  static_assert(!writable<decltype((std::declval<Model&>().field)), value>, #field " is writable"); \
  static_assert(std::is_const_v<std::remove_reference_t<decltype((std::declval<Model&>().field))>>, #field)

WHIP_READ_ONLY(nv, int);
WHIP_READ_ONLY(nq, int);
WHIP_READ_ONLY(parent, std::vector<int>);
WHIP_READ_ONLY(joint_origin, std::vector<Vec3>);
WHIP_READ_ONLY(axis, std::vector<Vec3>);
WHIP_READ_ONLY(inertia, std::vector<Inertia>);
WHIP_READ_ONLY(stiffness, Eigen::VectorXd);
WHIP_READ_ONLY(damping, Eigen::VectorXd);
WHIP_READ_ONLY(pivot_scale, std::vector<double>);
WHIP_READ_ONLY(joint_names, std::vector<std::string>);
WHIP_READ_ONLY(gravity, Vec3);
WHIP_READ_ONLY(tip_body, int);
WHIP_READ_ONLY(tip_offset, Vec3);
WHIP_READ_ONLY(summary, ModelSummary);
WHIP_READ_ONLY(joint, std::vector<Joint>);
WHIP_READ_ONLY(general_joints, int);
WHIP_READ_ONLY(axis_aligned, bool);
WHIP_READ_ONLY(body_matrix, std::vector<Mat6>);
WHIP_READ_ONLY(body_sym, std::vector<SymInertia6>);
WHIP_READ_ONLY(planar, bool);
WHIP_READ_ONLY(planar_model, PlanarModel);
// Elements too: model.stiffness[0] = 1 and model.parent[0] = 1 do not compile.
static_assert(!writable<decltype(std::declval<const Eigen::VectorXd&>()[0]), double>);
static_assert(!writable<decltype(std::declval<const std::vector<int>&>()[0]), int>);
#undef WHIP_READ_ONLY

}  // namespace

TEST_CASE("A changed tree is rebuilt with fresh derived constants", "[model]") {
  WhipSpec w = WhipSpec::uniform(5, 0.1, 0.02, 0.3, 0.01);
  w.spatial = true;
  w.node_radius = 0.01;
  const Model model = build_model(w, ArmKind::spatial);
  REQUIRE(model.axis_aligned);
  REQUIRE(model.general_joints == 0);

  ModelBuilder b(model);
  const Vec3 tilted(0.6, 0.0, 0.8);
  b.set_axis(2, tilted);
  const Model changed = b.build();
  REQUIRE(changed.axis[2] == tilted);
  REQUIRE(changed.joint[2].kind == JointKind::general_hinge);
  REQUIRE(changed.joint[2].axis == tilted);
  REQUIRE(changed.general_joints == 1);
  REQUIRE_FALSE(changed.axis_aligned);
  REQUIRE(model.joint[2].kind != JointKind::general_hinge);  // the original is untouched
  // Its Data is sized by the new kinds, and the dynamics differ.
  Data d0(model), d1(changed);
  REQUIRE(d0.general_rotation.empty());
  REQUIRE(d1.general_rotation.size() == 1);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nv, 0.3);
  REQUIRE((crba(model, d0, q) - crba(changed, d1, q)).cwiseAbs().maxCoeff() > 1e-6);
  REQUIRE_THROWS_AS(b.set_axis(2, Vec3(1.0, 1.0, 0.0)), InputError);
  REQUIRE_THROWS_AS(b.set_axis(model.nv, tilted), InputError);

  // Copies and assignment keep the views bound to their own fields.
  Model copy = model;
  copy = changed;
  REQUIRE(copy.general_joints == 1);
  REQUIRE(&copy.nv != &changed.nv);
  REQUIRE(model.general_joints == 0);
}

TEST_CASE("The planar form is derived only for models in the x-z plane", "[model]") {
  const Model planar = build_model(WhipSpec::uniform(4, 0.1, 0.02, 0.3, 0.01), ArmKind::planar);
  REQUIRE(planar.planar);
  REQUIRE(planar.planar_model.body_sym.size() == static_cast<std::size_t>(planar.nv));
  Data data(planar);
  REQUIRE(data.body3.size() == static_cast<std::size_t>(planar.nv));
  REQUIRE(data.body6.empty());  // no scratch of the spatial representation
  ModelBuilder b(planar);
  b.set_axis(0, Vec3(1.0, 0.0, 0.0));
  const Model off = b.build();
  REQUIRE_FALSE(off.planar);
  REQUIRE(off.planar_model.body_sym.empty());
  Data d2(off);
  REQUIRE(d2.body3.empty());
  REQUIRE(d2.body6.size() == static_cast<std::size_t>(off.nv));
}
