// The authors' thesis-era MJCF files (tests/data, BSD-3), imported, against
// MuJoCo 2.2 running those very files with contacts off: the same L* at the
// thesis's optima. The node spheres keep their inertia: the presets at the
// files' radius, exported, give MuJoCo the same L* too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <Eigen/Eigenvalues>
#include <mujoco/mujoco.h>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "core/builders.hpp"
#include "core/io/mjcf_import.hpp"
#include "core/presets.hpp"
#include "optimize/thesis_data.hpp"

using namespace whip;

TEST_CASE("the authors' N10, N25 and T1 files give MuJoCo's L* at the thesis optima", "[mujoco][mjcf]") {
  struct Case {
    const char* file;
    const char* preset;
    TaskKind kind;
    ArmKind arm;
    double radius;
  };
  const Case cases[] = {{"1_2D_model_w_N10.xml", "short", TaskKind::planar, ArmKind::planar, 0.02},
                        {"1_2D_model_w_N25.xml", "fitted", TaskKind::planar, ArmKind::planar, 0.02},
                        {"1_3D_model_w_N25_T1.xml", "fitted", TaskKind::spatial, ArmKind::spatial, 0.012}};
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const std::string path = std::string(WHIP_TEST_DATA_DIR) + "/" + c.file;
    const MjcfImport r = load_mjcf_file(path);
    const Model imported = r.config.build();
    TaskOptions o;
    o.target = *r.config.target;
    o.gains = c.kind == TaskKind::planar ? ImpedanceGains::planar() : ImpedanceGains::spatial();
    const WhipTask task(imported, c.kind, o);
    const ThesisOptimum opt = thesis_optimum(to_string(c.kind), c.preset, 1);
    const mujoco::MjcfFile file{path, r.joint_names, r.tree.tip_name, r.tree.tip_is_site};
    const mujoco::TaskCheck on_file = mujoco::check_task(task, opt.params_vector(), &file);

    // The preset at the file's node radius, exported to MuJoCo (the cross-check of docs/mujoco-crosscheck.md).
    WhipSpec w = preset(c.preset).whip;
    w.spatial = c.kind == TaskKind::spatial;
    w.node_radius = c.radius;
    const Model from_preset = build_model(w, c.arm);
    const WhipTask preset_task(from_preset, c.kind, o);
    const mujoco::TaskCheck exported = mujoco::check_task(preset_task, opt.params_vector());
    CAPTURE(on_file.L_star_ours, on_file.L_star_mujoco, exported.L_star_ours, exported.L_star_mujoco,
            on_file.t_star_ours, on_file.t_star_mujoco, on_file.tip_diff_1s_m, opt.L_star);
    REQUIRE(std::abs(on_file.L_star_ours - on_file.L_star_mujoco) <= 1e-9);
    REQUIRE(on_file.t_star_ours == on_file.t_star_mujoco);
    REQUIRE(on_file.tip_diff_1s_m <= 1e-9);
    REQUIRE(std::abs(exported.L_star_ours - on_file.L_star_ours) <= 1e-9);
    REQUIRE(std::abs(exported.L_star_mujoco - on_file.L_star_mujoco) <= 1e-9);
    // Spheres matter: the point-mass whip lands elsewhere (the inertia is not dropped).
    WhipSpec points = w;
    points.node_radius = 0.0;
    const Model point_model = build_model(points, c.arm);
    const TaskEvaluation p = WhipTask(point_model, c.kind, o).evaluate(opt.params_vector());
    REQUIRE(std::abs(p.L_star - on_file.L_star_ours) > 1e-6);
  }
}

TEST_CASE("geom masses and inertias are MuJoCo's: sphere, capsule, cylinder, box, ellipsoid, density", "[mujoco][mjcf]") {
  const char* geoms[] = {
      R"(<geom type="sphere" pos="0 0 -0.1" size="0.02" mass="0.1"/>)",
      R"(<geom type="capsule" fromto="0 0 0 0.03 0 -0.2" size="0.01" mass="0.05"/>)",
      R"(<geom type="cylinder" fromto="0 0 0 0 0 -0.2" size="0.015" mass="0.07"/><geom type="sphere" pos="0.01 0 -0.2" size="0.02" mass="0.1"/>)",
      R"(<geom type="capsule" pos="0 0 -0.1" size="0.01 0.1"/>)",  // density 1000
      R"(<geom type="box" pos="0 0.01 -0.1" size="0.01 0.02 0.03" mass="0.2"/><geom type="ellipsoid" pos="0 0 -0.2" size="0.01 0.02 0.03" density="500"/>)"};
  for (const char* g : geoms) {
    const std::string xml = std::string("<mujoco><option><flag contact=\"disable\"/></option><worldbody><body name=\"b\">"
                                        "<joint name=\"j\" axis=\"0 -1 0\"/>") + g + "</body></worldbody></mujoco>";
    CAPTURE(g);
    const MjcfTree t = parse_mjcf_tree(xml, "geoms.xml");
    REQUIRE(t.hinges.size() == 1);
    const Inertia& I = t.hinges[0].inertia;
    char error[500] = "";
    mjVFS* vfs = new mjVFS;
    mj_defaultVFS(vfs);
    mj_makeEmptyFileVFS(vfs, "g.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs, "g.xml")], xml.data(), xml.size());
    mjModel* m = mj_loadXML("g.xml", vfs, error, sizeof error);
    mj_deleteVFS(vfs);
    delete vfs;
    REQUIRE(m != nullptr);
    CAPTURE(I.mass, m->body_mass[1]);
    REQUIRE(std::abs(I.mass - m->body_mass[1]) <= 1e-14 * m->body_mass[1]);
    REQUIRE((I.com - Vec3(m->body_ipos[3], m->body_ipos[4], m->body_ipos[5])).norm() <= 1e-15);
    // MuJoCo keeps the principal moments (body_inertia) and axes (body_iquat): compare the moments.
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I.inertia_com);
    Vec3 ours = eig.eigenvalues(), theirs(m->body_inertia[3], m->body_inertia[4], m->body_inertia[5]);
    std::sort(ours.data(), ours.data() + 3);
    std::sort(theirs.data(), theirs.data() + 3);
    CAPTURE(ours.transpose(), theirs.transpose());
    REQUIRE((ours - theirs).cwiseAbs().maxCoeff() <= 1e-12 * theirs.maxCoeff());
    mj_deleteModel(m);
  }
}
