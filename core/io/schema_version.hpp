// The version of the outputs' layout (their keys and columns), raised when a
// key or column changes meaning or goes (issue 32). Every JSON output carries
// it as its top-level "schema_version", every CSV in its provenance line
// (core/io/provenance.hpp: "# whip <version> <describe> schema_version=<N>
// settings=<hash>"). A file without it was written before issue 32 (version 0);
// the readers read both.
#pragma once
#include <nlohmann/json.hpp>

namespace whip {

constexpr int schema_version = 1;
// `j` (a JSON object: one output's top level) with its "schema_version".
nlohmann::json with_schema_version(nlohmann::json j);

}  // namespace whip
