// Tables read from the thesis and kept in data/thesis/*.json (table 7.4: the
// landscape ranges; table C.1: the optimiser comparison), embedded in the
// library at build time by cmake/EmbedData.cmake: nothing reads the source
// tree at run time.
#pragma once
#include <string>
#include <vector>

namespace whip {

namespace detail {
struct EmbeddedThesisFile {
  const char* name;  // file name without .json, e.g. "table_7_4"
  const char* json;
};
const std::vector<EmbeddedThesisFile>& embedded_thesis_files();
}  // namespace detail

std::vector<std::string> thesis_data_names();
// The JSON text of data/thesis/<name>.json; throws InputError for an unknown name.
std::string thesis_data(const std::string& name);

}  // namespace whip
