// The authors' thesis-era MJCF files (tests/data, BSD-3), imported, against
// MuJoCo 2.2 running those very files with contacts off: the same L* at the
// thesis's optima. The node spheres keep their inertia: the presets at the
// files' radius, exported, give MuJoCo the same L* too.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "core/builders.hpp"
#include "core/mjcf_import.hpp"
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
