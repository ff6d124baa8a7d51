// The authors' later T4-T6 files (tests/data, BSD-3) run by MuJoCo 2.2.2 itself
// (contacts off), against our engine on the same files imported and on the
// built-in --target-index 4..6 at r = 0.02: the same L* at the authors'
// movements (their main_whip_sensitivity.py rows 4-6), with the thesis's K.
// MuJoCo 2.2.2 refuses the T4 and T6 files as they are: their target's rgba is
// written with commas ("0.4940, 0.1840, 0.5560, 1"; "problem reading attribute
// 'rgba'"). A colour changes no physics, so MuJoCo is given a copy with those
// commas made spaces, and nothing else changed (our importer reads no rgba).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "apps/studies/task_study.hpp"
#include "core/io/mjcf_import.hpp"
#include "optimize/authors_data.hpp"

using namespace whip;

namespace {

// The file with every rgba's commas replaced by spaces, in the temporary folder.
std::string mujoco_readable_copy(const std::string& path, int k) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::string out;
  const std::regex rgba("rgba=\"[^\"]*\"");
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), rgba); it != std::sregex_iterator(); ++it) {
    std::string attr = it->str();
    for (char& c : attr)
      if (c == ',') c = ' ';
    out += text.substr(last, static_cast<std::size_t>(it->position()) - last) + attr;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  out += text.substr(last);
  const std::filesystem::path copy =
      std::filesystem::temp_directory_path() / ("whip_mujoco_T" + std::to_string(k) + ".xml");
  std::ofstream(copy) << out;
  return copy.string();
}

}  // namespace

TEST_CASE("MuJoCo 2.2.2 on the authors' T4-T6 files gives our L* at their movements", "[mujoco][authors]") {
  for (int k = 4; k <= 6; ++k) {
    CAPTURE(k);
    const std::string path = std::string(WHIP_TEST_DATA_DIR) + "/3D_model_w_whip_T" + std::to_string(k) + ".xml";
    const MjcfImport r = load_mjcf_file(path);
    studies::TaskSetupOptions f;
    f.kind = TaskKind::spatial;
    f.model = r.config;
    const studies::TaskSetup file_task = studies::make_task(f);
    studies::TaskSetupOptions b;
    b.kind = TaskKind::spatial;
    b.model = studies::fitted_task_model(TaskKind::spatial);
    b.model.whip.node_radius = 0.02;
    b.target_index = k;
    const studies::TaskSetup built_in = studies::make_task(b);
    const mujoco::MjcfFile file{mujoco_readable_copy(path, k), r.joint_names, r.tree.tip_name, r.tree.tip_is_site};
    const mujoco::TaskCheck c = mujoco::check_task(*file_task.task, authors_movement(k), &file);
    const TaskEvaluation ours = built_in.task->evaluate(authors_movement(k));
    CAPTURE(c.L_star_ours, c.L_star_mujoco, c.t_star_ours, c.t_star_mujoco, c.tip_diff_1s_m, ours.L_star);
    REQUIRE(std::abs(c.L_star_ours - c.L_star_mujoco) <= 1e-9);
    REQUIRE(c.t_star_ours == c.t_star_mujoco);
    REQUIRE(c.tip_diff_1s_m <= 1e-9);
    REQUIRE(std::abs(ours.L_star - c.L_star_mujoco) <= 1e-9);
    if (k == 4) REQUIRE(std::abs(c.L_star_mujoco - 0.04983) <= 5e-6);  // the MuJoCo number
  }
}
