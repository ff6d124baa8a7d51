// Where a result file came from: the whip version, `git describe` of the
// source it was built from (embedded at build time; "unknown" outside git),
// the command line, a hash of the resolved settings, and the date. Every JSON
// result carries it as a "provenance" object, every CSV as its first line
// "# whip <version> <describe> schema_version=<N> settings=<hash>" (CSV readers
// skip '#' lines; the schema version: core/io/schema_version.hpp).
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace whip {

const char* whip_version();   // "0.1.0"
const char* git_describe();   // "v0.1.0-12-gabcdef0-dirty", or "unknown"

// The program's command line, set once by the program (the CLI's main).
void set_command_line(int argc, const char* const* argv);
const std::string& command_line();

// 64-bit FNV-1a of `text`, as 16 hex digits.
std::string settings_hash(std::string_view text);

struct Provenance {
  std::string version, describe, command, settings_hash, date;  // date: UTC, ISO 8601
};
// Provenance of a result whose resolved settings are described by `settings`
// (any canonical text: equal settings give equal text, hence equal hashes).
Provenance make_provenance(std::string_view settings);
std::string csv_provenance_line(const Provenance& p);  // with its '\n'
nlohmann::json to_json(const Provenance& p);

}  // namespace whip
