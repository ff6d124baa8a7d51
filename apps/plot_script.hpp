// `--plot [DIR | FILE]` of the commands that draw figures (modes, spectrum,
// decay-fit): the command writes its data next to the image and runs a
// matplotlib script of apps/plots/ on them.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace whip::cli {

struct PlotTarget {
  std::filesystem::path image;  // FILE, or DIR/<name>.png
  // A data file beside the image: its stem + suffix ("out/modes.png", "_data.json" -> "out/modes_data.json").
  std::filesystem::path data(const std::string& suffix) const;
};

// `arg` as given to --plot: empty (a bare --plot) means `default_dir`; a name
// ending in .png, .pdf or .svg is the image itself; anything else is a
// directory, holding <name>.png. The folder is created; InputError if it cannot be.
PlotTarget plot_target(const std::string& arg, const std::string& default_dir, const std::string& name);

// A CSV with a header line `names` and one column per vector (equal lengths),
// %.17g; InputError when it cannot be written.
void write_columns(const std::filesystem::path& path, const std::vector<std::string>& names,
                   const std::vector<const Eigen::VectorXd*>& columns);

// Runs `python apps/plots/<script> args...` and waits; its stdout is dropped,
// so that --json output stays one object, its stderr kept. The interpreter is
// $WHIP_PYTHON, else /usr/bin/python3 when present (Debian's, with
// python3-matplotlib), else python3 on PATH; the scripts' folder is
// $WHIP_PLOTS_DIR, else this source tree's apps/plots. Throws PlotError
// (exit 1) when the script cannot run or fails.
void run_plot_script(const std::string& script, const std::vector<std::string>& args);

// Writes `data` to the target's <stem>_data.json and runs `script` on it
// (script DATA.json --out IMAGE); returns the image's path.
std::string draw_plot(const PlotTarget& target, const std::string& script, const nlohmann::json& data);

}  // namespace whip::cli
