#include "apps/studies/energy_records.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/text.hpp"

namespace whip::studies {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSettingsFile = "energy_settings.txt";
constexpr int kSchemaVersion = 1;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool holds_energy_files(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == kSettingsFile || name.rfind("energy_", 0) == 0) return true;
  }
  return false;
}

}  // namespace

void open_energy_folder(const std::string& dir, const std::string& settings, bool resume, bool force) {
  if (resume && force) throw InputError("resume with force: expected at most one of them");
  const fs::path file = fs::path(dir) / kSettingsFile;
  const bool held = holds_energy_files(dir);
  if (held && !resume && !force)
    throw InputError(fmt::format("output directory '{}' already holds an energy study: expected resume (continue it), "
                                 "force (replace it) or another folder",
                                 dir));
  if (resume && held) {
    if (!fs::is_regular_file(file))
      throw InputError(fmt::format("output directory '{}' holds energy files but no {}: expected the folder of an "
                                   "energy study of this whip version to resume",
                                   dir, kSettingsFile));
    const std::string there = read_text(file);
    if (there != settings)
      throw InputError(fmt::format("output directory '{}' holds an energy study of other settings ({}): expected the "
                                   "same method, chain, duration and integrator to resume it",
                                   dir, first_line_difference(there, settings)));
    return;
  }
  if (force) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("energy_", 0) == 0 && e.is_regular_file()) fs::remove(e.path());
    }
  }
  write_file(file, settings);
}

std::string energy_record_path(const std::string& dir, EnergyMethod method, int nodes) {
  return (fs::path(dir) / fmt::format("energy_{}_N{}.json", to_string(method), nodes)).string();
}

void write_energy_record(const std::string& path, const EnergyRun& s, const std::string& settings) {
  const nlohmann::json j = {{"schema_version", kSchemaVersion},
                            {"settings_hash", settings_hash(settings)},
                            {"nodes", s.nodes},
                            {"ok", s.ok},
                            {"message", s.message},
                            {"E0", s.E0},
                            {"E_end", s.E_end},
                            {"E_rest", s.E_rest},
                            {"drift_rel", s.drift_rel},
                            {"drift_rel_dynamic", s.drift_rel_dynamic},
                            {"max_dev_rel", s.max_dev_rel},
                            {"trend_rel", s.trend_rel},
                            {"trend_stderr_rel", s.trend_stderr_rel},
                            {"steps", s.steps},
                            {"evaluations", s.evaluations},
                            {"wall_s", s.wall_s}};
  write_file(path, j.dump(1) + "\n");
}

std::optional<EnergyRun> read_energy_record(const std::string& path, const std::string& settings) {
  if (!fs::is_regular_file(path)) return std::nullopt;
  EnergyRun s;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_text(path));
    if (j.at("schema_version").get<int>() != kSchemaVersion || j.at("settings_hash") != settings_hash(settings))
      throw InputError(fmt::format("energy record '{}' is of another version or other settings: expected this "
                                   "study's (remove it to rerun that N)",
                                   path));
    j.at("nodes").get_to(s.nodes);
    j.at("ok").get_to(s.ok);
    j.at("message").get_to(s.message);
    for (auto [key, value] : {std::pair{"E0", &s.E0}, {"E_end", &s.E_end}, {"E_rest", &s.E_rest},
                              {"drift_rel", &s.drift_rel}, {"drift_rel_dynamic", &s.drift_rel_dynamic},
                              {"max_dev_rel", &s.max_dev_rel}, {"trend_rel", &s.trend_rel},
                              {"trend_stderr_rel", &s.trend_stderr_rel}, {"wall_s", &s.wall_s}})
      *value = j.at(key).is_null() ? std::nan("") : j.at(key).get<double>();  // a NaN is written as null
    j.at("steps").get_to(s.steps);
    j.at("evaluations").get_to(s.evaluations);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("energy record '{}' cannot be read ({}): expected the JSON this study writes (remove "
                                 "it to rerun that N)",
                                 path, e.what()));
  }
  return s;
}

}  // namespace whip::studies
