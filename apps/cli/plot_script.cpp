#include "apps/cli/plot_script.hpp"

#include <unistd.h>

#include <cstdlib>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/script_process.hpp"
#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/io/schema_version.hpp"


namespace whip::cli {
namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

std::string python_interpreter() {
  const std::string debian = "/usr/bin/python3";
  return env_or("WHIP_PYTHON", access(debian.c_str(), X_OK) == 0 ? debian : "python3");
}

// The scripts next to the executable: P/bin/whip finds P/share/whip/plots
// (cmake --install), build/whip finds build/share/whip/plots (CMake links it to
// apps/plots). Nothing of the build machine's source path is baked in.
std::filesystem::path plots_dir() {
  const char* v = std::getenv("WHIP_PLOTS_DIR");
  if (v && *v) return v;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "apps/plots";
  const std::filesystem::path bin = exe.parent_path();
  for (const std::filesystem::path& dir : {bin / ".." / "share" / "whip" / "plots", bin / "share" / "whip" / "plots"})
    if (std::filesystem::is_directory(dir, ec)) return dir.lexically_normal();
  return bin / ".." / "share" / "whip" / "plots";
}

}  // namespace

void add_plot_option(CLI::App& app, std::optional<std::string>& plot, const std::string& what, const PlotKind& kind) {
  app.add_option_function<std::string>(
         "--plot", [&plot](const std::string& v) { plot = v; },
         fmt::format("Draw {}: DIR/{}.png (default {}) or FILE.png, with the data beside it (python3 apps/plots/{})",
                     what, kind.name, kind.default_dir, kind.script))
      ->expected(0, 1)
      ->type_name("[DIR|FILE]");
}

std::filesystem::path PlotTarget::data(const std::string& suffix) const {
  return image.parent_path() / (image.stem().string() + suffix);
}

PlotTarget plot_target(const std::string& arg, const PlotKind& kind) {
  const std::filesystem::path p = arg.empty() ? std::filesystem::path(kind.default_dir) : std::filesystem::path(arg);
  const std::string ext = p.extension().string();
  const bool file = ext == ".png" || ext == ".pdf" || ext == ".svg";
  PlotTarget t;
  t.image = file ? p : p / (std::string(kind.name) + ".png");
  const std::filesystem::path dir = t.image.parent_path();
  try {
    create_output_folder(dir);
  } catch (const InputError& e) {
    throw InputError(fmt::format("--plot '{}': {}", arg, e.what()));
  }
  return t;
}

void write_columns(const std::filesystem::path& path, const std::vector<std::string>& names,
                   const std::vector<const Eigen::VectorXd*>& columns) {
  OutputFile f(path);
  f << csv_provenance_line(make_provenance(command_line()));
  for (std::size_t c = 0; c < names.size(); ++c) f << (c ? "," : "") << names[c];
  f << '\n';
  const Eigen::Index rows = columns.empty() ? 0 : columns.front()->size();
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) f << (c ? "," : "") << fmt::format("{:.17g}", (*columns[c])[r]);
    f << '\n';
  }
  f.commit();
}

void run_plot_script(const std::string& script, std::vector<std::string> args, const std::vector<std::string>& outputs) {
  const std::string python = python_interpreter();
  const std::string path = (plots_dir() / script).string();
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> renames;  // temporary, final
  for (std::string& a : args)
    for (const std::string& out : outputs)
      if (a == out) {
        const std::filesystem::path final_path(out);
        std::filesystem::path temporary = final_path.parent_path() / (final_path.stem().string() + ".part-" +
                                                                      std::to_string(::getpid()) +
                                                                      final_path.extension().string());
        renames.emplace_back(temporary, final_path);
        a = temporary.string();
      }
  std::string errors;
  const int status = spawn_script(python, path, args, errors);
  std::error_code ec;
  if (status != 0) {
    for (const auto& r : renames) std::filesystem::remove(r.first, ec);
    const std::string why = last_line(errors);
    std::string targets;
    for (const auto& r : renames) targets += (targets.empty() ? " drawing '" : "', '") + r.second.string();
    if (!targets.empty()) targets += "'";
    throw PlotError(fmt::format("plot script {}{} failed (status {}): {}", path, targets, status,
                                why.empty() ? "expected python3 with matplotlib (Debian python3-matplotlib; "
                                              "WHIP_PYTHON picks the interpreter)"
                                            : why));
  }
  for (const auto& r : renames) {
    std::filesystem::rename(r.first, r.second, ec);
    if (ec) throw IoError(r.second.string(), "rename into place", ec.message());
  }
}

std::string draw_plot(const PlotTarget& target, const PlotKind& kind, const nlohmann::json& data) {
  const std::string path = target.data("_data.json").string();
  write_file(path, with_schema_version(data).dump() + '\n');
  run_plot_script(kind.script, {path, "--out", target.image.string()}, {target.image.string()});
  return target.image.string();
}

}  // namespace whip::cli
