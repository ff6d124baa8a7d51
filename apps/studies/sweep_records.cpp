#include "apps/studies/sweep_records.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/output_file.hpp"

namespace whip::studies {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string sweep_shard_path(const std::string& dir, int rank, int worker, int attempt) {
  return (fs::path(dir) / "records" / fmt::format("r{}-w{}-a{}.jsonl", rank, worker, attempt)).string();
}

SweepRecords read_sweep_records(const std::string& dir, long points) {
  SweepRecords r;
  const fs::path folder = fs::path(dir) / "records";
  if (!fs::is_directory(folder)) return r;
  static const std::regex name(R"(r\d+-w\d+-a(\d+)\.jsonl)");
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    r.last_attempt = std::max(r.last_attempt, std::stoi(m[1]));
    const std::string text = read_text(entry.path());
    std::size_t begin = 0;
    while (begin < text.size()) {
      const std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) {  // a torn last line: its point is redone
        ++r.torn;
        break;
      }
      const nlohmann::json rec = nlohmann::json::parse(text.begin() + static_cast<long>(begin),
                                                       text.begin() + static_cast<long>(end), nullptr, false);
      begin = end + 1;
      if (!rec.is_object() || !rec.contains("index") || !rec["index"].is_number_integer()) {
        ++r.torn;
        continue;
      }
      const long index = rec["index"].get<long>();
      if (index < 0 || index >= points) continue;
      if (!r.by_index.emplace(index, rec).second) ++r.duplicates;
    }
  }
  return r;
}

void check_sweep_folder(const std::string& dir, const std::string& canonical, bool resume) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(fmt::format("output folder '{}' is a file: expected a folder", dir));
  const fs::path spec = fs::path(dir) / "spec.json";
  if (fs::exists(spec)) {
    const std::string there = nlohmann::json::parse(read_text(spec), nullptr, false).dump();
    if (there != canonical)
      throw InputError(fmt::format("output folder '{}' holds another sweep (its spec.json differs): expected the same "
                                   "spec, or another folder",
                                   dir));
    if (!resume)
      throw InputError(fmt::format("output folder '{}' already holds this sweep: expected resume, or an empty folder",
                                   dir));
    return;
  }
  const fs::path records = fs::path(dir) / "records";
  if (fs::is_directory(records) && !fs::is_empty(records))
    throw InputError(fmt::format("output folder '{}' holds records but no spec.json: expected a sweep's folder", dir));
}

void write_sweep_spec(const std::string& dir, const std::string& canonical) {
  create_output_folder(dir);
  create_output_folder(fs::path(dir) / "records");
  const fs::path spec = fs::path(dir) / "spec.json";
  if (!fs::exists(spec)) write_file(spec, nlohmann::json::parse(canonical).dump(2) + "\n");
}

}  // namespace whip::studies
