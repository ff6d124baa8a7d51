// `--plot [DIR | FILE]` of the commands that draw figures (modes, spectrum,
// decay-fit): the command writes its data next to the image and runs a
// matplotlib script of apps/plots/ on them.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace CLI {
class App;
}

namespace whip::cli {

// One command's figure: where a bare --plot writes, the image's name, the script.
struct PlotKind {
  const char* default_dir;  // "out/modes"
  const char* name;         // "modes": DIR/modes.png
  const char* script;       // "plot_modes.py" in apps/plots
};

// Registers `--plot [DIR|FILE]` on `app`: a bare --plot stores "" (the
// kind's default folder). `what` says what is drawn; the help adds where.
void add_plot_option(CLI::App& app, std::optional<std::string>& plot, const std::string& what, const PlotKind& kind);

struct PlotTarget {
  std::filesystem::path image;  // FILE, or DIR/<name>.png
  // A data file beside the image: its stem + suffix ("out/modes.png", "_data.json" -> "out/modes_data.json").
  std::filesystem::path data(const std::string& suffix) const;
};

// `arg` as given to --plot: empty (a bare --plot) means the kind's default
// folder; a name ending in .png, .pdf or .svg is the image itself; anything
// else is a directory, holding <name>.png. The folder is created; InputError if it cannot be.
PlotTarget plot_target(const std::string& arg, const PlotKind& kind);

// A CSV with a header line `names` and one column per vector (equal lengths),
// %.17g; InputError when it cannot be written.
void write_columns(const std::filesystem::path& path, const std::vector<std::string>& names,
                   const std::vector<const Eigen::VectorXd*>& columns);

// Runs `python apps/plots/<script> args...` and waits; its stdout is dropped,
// so that --json output stays one object. Each argument that names one of
// `outputs` is replaced by a temporary name beside it (the same extension),
// renamed into place when the script succeeds and removed when it fails, so
// no reader sees half an image. A failure's stderr (a traceback) ends in the
// PlotError's one line: its last line. The interpreter is
// $WHIP_PYTHON, else /usr/bin/python3 when present (Debian's, with
// python3-matplotlib), else python3 on PATH; the scripts' folder is
// $WHIP_PLOTS_DIR, else ../share/whip/plots next to the executable (an
// install), else share/whip/plots beside it (the build tree). Throws PlotError
// (exit 4) when the script cannot run or fails.
void run_plot_script(const std::string& script, std::vector<std::string> args,
                     const std::vector<std::string>& outputs);

// Writes `data` to the target's <stem>_data.json and runs the kind's script on
// it (script DATA.json --out IMAGE); returns the image's path.
std::string draw_plot(const PlotTarget& target, const PlotKind& kind, const nlohmann::json& data);

}  // namespace whip::cli
