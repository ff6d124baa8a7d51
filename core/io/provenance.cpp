#include "core/io/provenance.hpp"

#include <cstdint>
#include <ctime>

#include <fmt/format.h>

#include "core/io/schema_version.hpp"

namespace whip {

namespace detail {
const char* embedded_version();   // generated/build_info.cpp (cmake/WhipDescribe.cmake)
const char* embedded_describe();
}  // namespace detail

const char* whip_version() { return detail::embedded_version(); }
const char* git_describe() { return detail::embedded_describe(); }

namespace {
std::string& command_line_storage() {
  static std::string line;
  return line;
}
}  // namespace

void set_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i) line += ' ';
    line += argv[i];
  }
  command_line_storage() = line;
}

const std::string& command_line() { return command_line_storage(); }

std::string settings_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64-bit offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV prime
  }
  return fmt::format("{:016x}", h);
}

Provenance make_provenance(std::string_view settings) {
  Provenance p{whip_version(), git_describe(), command_line(), settings_hash(settings), {}};
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.date = buf;
  return p;
}

std::string csv_provenance_line(const Provenance& p) {
  return fmt::format("# whip {} {} schema_version={} settings={}\n", p.version, p.describe, schema_version,
                     p.settings_hash);
}

nlohmann::json with_schema_version(nlohmann::json j) {
  j["schema_version"] = schema_version;
  return j;
}

nlohmann::json to_json(const Provenance& p) {
  return {{"version", p.version},
          {"git_describe", p.describe},
          {"command", p.command},
          {"settings_hash", p.settings_hash},
          {"date", p.date}};
}

}  // namespace whip
