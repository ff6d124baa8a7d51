#include "apps/cli/machine.hpp"

#include <fstream>
#include <thread>

#include <fmt/format.h>

#if WHIP_WITH_MUJOCO
#include "apps/mujoco/mj_whip.hpp"
#endif

namespace whip::cli {

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return fmt::format("{} ({} hardware threads)", line.substr(colon + 2),
                                                         std::thread::hardware_concurrency());
    }
  return "unknown CPU";
}

std::string build_summary() {
#if defined(__clang__)
  std::string compiler = fmt::format("clang {}.{}", __clang_major__, __clang_minor__);
#elif defined(__GNUC__)
  std::string compiler = fmt::format("gcc {}.{}", __GNUC__, __GNUC_MINOR__);
#else
  std::string compiler = "unknown compiler";
#endif
#ifdef NDEBUG
  compiler += ", optimised (NDEBUG)";
#else
  compiler += ", debug (assertions on)";
#endif
#if WHIP_WITH_MUJOCO
  return fmt::format("{}; MuJoCo {}", compiler, mujoco::version());
#else
  return fmt::format("{}; MuJoCo support not built", compiler);
#endif
}

}  // namespace whip::cli
