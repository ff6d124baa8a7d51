// `whip animate TRAJECTORY.csv --out FILE.gif|.mp4|.html [--slow X] [--fps N] [--steady] [--frame FILE.png]`:
// a movie of the arm and the whip from a `whip evaluate --out` CSV, drawn by
// apps/plots/animate.py (matplotlib; Pillow for GIF, ffmpeg for MP4), or the
// browser viewer (apps/plots/whip_viewer.py, three.js of Debian libjs-three).
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/plot_script.hpp"
#include "apps/studies/trajectory_csv.hpp"
#include "core/error.hpp"

namespace whip::cli {
namespace {

struct AnimateOptions {
  std::string trajectory, out, frame;
  double slow = 1.0;
  int fps = 25;
  bool steady = false;
  bool force = false;
  bool json = false;
  bool quiet = false;
};

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((std::filesystem::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

// The three.js that the HTML viewer inlines: $WHIP_THREE_DIR (as apps/plots/whip_viewer.py reads it), else Debian's.
std::string three_js() {
  const char* dir = std::getenv("WHIP_THREE_DIR");
  return (std::filesystem::path(dir && *dir ? dir : "/usr/share/javascript/three") / "three.min.js").string();
}

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

void run_animate(const AnimateOptions& o) {
  (void)studies::read_trajectory_csv(o.trajectory);  // every row checked before a plot script sees the file
  const std::string ext = extension(o.out);
  if (ext != ".gif" && ext != ".mp4" && ext != ".html")
    throw InputError(fmt::format("--out {}: expected FILE.gif, FILE.mp4 or FILE.html", o.out));
  if (ext == ".mp4" && !on_path("ffmpeg"))
    throw InputError(fmt::format("--out {}: MP4 needs ffmpeg on PATH (Debian ffmpeg): expected a .gif", o.out));
  if (ext == ".html" && !std::filesystem::is_regular_file(three_js()))
    throw InputError(fmt::format("--out {}: the viewer needs {} (Debian libjs-three)", o.out, three_js()));
  if (!(o.slow > 0.0) || !std::isfinite(o.slow) || o.slow > 1000.0)
    throw InputError(fmt::format("--slow {}: expected a factor 0 < X <= 1000", o.slow));
  if (o.fps < 1 || o.fps > 120) throw InputError(fmt::format("--fps {}: expected an integer 1 <= N <= 120", o.fps));
  if (!o.frame.empty() && extension(o.frame) != ".png")
    throw InputError(fmt::format("--frame {}: expected FILE.png", o.frame));
  for (const std::string& file : {o.out, o.frame}) {
    if (!o.force && !file.empty() && std::filesystem::exists(file))
      throw InputError(fmt::format("{}: the file already exists: expected --force to overwrite it, or another name", file));
    const std::filesystem::path dir = std::filesystem::path(file).parent_path();
    std::error_code ec;
    if (!file.empty() && !dir.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError(dir.string(), "create the folder", ec.message());
  }
  std::vector<std::string> args = {o.trajectory, "--out", o.out, "--slow", fmt::format("{}", o.slow), "--fps",
                                   std::to_string(o.fps)};
  if (!o.frame.empty()) {
    args.emplace_back("--frame");
    args.push_back(o.frame);
  }
  if (o.steady) args.emplace_back("--steady");
  run_plot_script("animate.py", args, {o.out, o.frame});
  if (o.json)
    print_json(nlohmann::json{{"out", o.out},
                                      {"frame", o.frame.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.frame)},
                                      {"slow", o.slow},
                                      {"steady", o.steady},
                                      {"fps", o.fps}}
                           );
  else
    fmt::print("{}{}\n", o.out, o.frame.empty() ? "" : fmt::format(" and {}", o.frame));
}

}  // namespace

void register_animate(CLI::App& app) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* sub = app.add_subcommand(
      "animate", "Movie or browser viewer of the arm and the whip from a trajectory CSV (apps/plots/animate.py)");
  sub->add_option("trajectory", o->trajectory, "CSV from `whip evaluate --out`")->required()->type_name("FILE.csv");
  sub->add_option("--out", o->out, "FILE.gif (Pillow), FILE.mp4 (ffmpeg) or FILE.html (one self-contained page)")
      ->required()
      ->type_name("FILE");
  add_number_option(*sub, "--slow", o->slow, "Slow-motion factor X: the movie lasts X times the simulated time " + default_note(o->slow));
  sub->add_option("--fps", o->fps, "Frames per second " + default_note(o->fps) + ": with --steady the movie has round(X T fps) frames");
  sub->add_flag("--steady", o->steady, "No extra slow motion while the tip moves over 2 % of the view per frame");
  sub->add_flag("--force", o->force, "Overwrite an existing --out or --frame file instead of refusing");
  sub->add_option("--frame", o->frame, "Also write the frame at the tip's closest approach here")->type_name("FILE.png");
  add_json_flag(*sub, o->json, "{out, frame, slow, fps}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_animate(*o); });
}

}  // namespace whip::cli
