#include "apps/cli/bench_separate.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "apps/cli/head_to_head.hpp"
#include "apps/cli/task_options.hpp"
#include "core/error.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

// The child's JSON on its stdout, or null when it could not run or failed.
nlohmann::json run_child(const std::string& engine, int repeats, long steps) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return nullptr;
  const std::string command = fmt::format("'{}' bench --engine-alone {} --repeats {} --steps {} --quiet 2>/dev/null",
                                          exe.string(), engine, repeats, steps);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return nullptr;
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;) out.append(buffer, n);
  if (pclose(pipe.release()) != 0) return nullptr;
  return nlohmann::json::parse(out, nullptr, false);  // a discarded (invalid) value on garbage
}

}  // namespace

nlohmann::json engine_alone_rows(const std::string& engine, int repeats, long steps) {
  if (engine != "whip" && engine != "mujoco")
    throw InputError(fmt::format("--engine-alone {}: expected whip or mujoco", engine));
  nlohmann::json rows;
  for (const char* kind : {"planar", "spatial"}) {
    const ResolvedTask r = resolve_preset_task(TaskCliOptions{}, kind, "fitted", 1);
    const std::optional<double> us =
        time_task_alone(*r.task, thesis_optimum(kind, "fitted", 1).params_vector(), engine == "mujoco", repeats, steps);
    rows[kind] = us ? nlohmann::json(*us) : nlohmann::json(nullptr);
  }
  return rows;
}

nlohmann::json separate_process_rows(int repeats, long steps) {
  const nlohmann::json ours = run_child("whip", repeats, steps), theirs = run_child("mujoco", repeats, steps);
  if (!ours.is_object() || !theirs.is_object()) return nullptr;
  nlohmann::json rows;
  for (const char* kind : {"planar", "spatial"}) {
    if (!ours[kind].is_number() || !theirs[kind].is_number()) return nullptr;
    const double a = ours[kind].get<double>(), b = theirs[kind].get<double>();
    rows[kind] = {{"step_us_ours", a}, {"step_us_mujoco", b}, {"speedup", b / a}};
  }
  return rows;
}

void print_separate_rows(const nlohmann::json& rows) {
  if (rows.is_null()) return fmt::print("\nseparate processes: n/a (MuJoCo not built in, or a child run failed)\n");
  fmt::print("\nper controlled step, each engine in its own process (median of the same rounds)\n");
  fmt::print("| model | whip [us] | MuJoCo [us] | speed-up |\n|---|---|---|---|\n");
  for (const char* kind : {"planar", "spatial"})
    fmt::print("| {} | {:.2f} | {:.2f} | {:.2f}x |\n", kind, rows[kind]["step_us_ours"].get<double>(),
               rows[kind]["step_us_mujoco"].get<double>(), rows[kind]["speedup"].get<double>());
}

}  // namespace whip::cli
