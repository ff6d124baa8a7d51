// Tables read from the thesis and kept in data/thesis/*.json (table 7.4: the
// landscape ranges; table C.1: the optimiser comparison; optima: tables 7.3,
// 7.5 and 8.2), embedded in the
// library at build time by cmake/EmbedJson.cmake: nothing reads the source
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

// An optimum of the thesis (data/thesis/optima.json).
struct ThesisOptimum {
  std::string task, whip;  // "planar" | "spatial", a preset name
  int target = 1;          // spatial target index (1 for planar)
  std::string table;       // "7.3", "7.5", "8.2"
  std::vector<double> params;
  double L_star = 0.0;
  Eigen::VectorXd params_vector() const {
    return Eigen::Map<const Eigen::VectorXd>(params.data(), static_cast<Eigen::Index>(params.size()));
  }
};
std::vector<ThesisOptimum> thesis_optima();
// Throws InputError when the thesis has no optimum for (task, whip, target).
ThesisOptimum thesis_optimum(const std::string& task, const std::string& whip, int target = 1);
// Table 8.2's optimum for spatial target 1, 2 or 3; InputError for another index.
ThesisOptimum thesis_spatial_optimum(int target_index);

}  // namespace whip
