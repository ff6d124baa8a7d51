// Tables read from the thesis and kept in data/thesis/*.json (table 7.4: the
// landscape ranges; table 8.2: the spatial optima; table C.1: the optimiser
// comparison), embedded in the
// library at build time by cmake/EmbedData.cmake: nothing reads the source
// tree at run time.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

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

// Table 8.2: the spatial task's optimum for target 1, 2 or 3 (phi_i, phi_f, D)
// and the L* the thesis reports for it. Throws InputError for another index.
struct ThesisOptimum {
  Eigen::VectorXd params;
  double L_star = 0.0;
};
ThesisOptimum thesis_spatial_optimum(int target_index);

}  // namespace whip
