#include "optimize/thesis_data.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace whip {

std::vector<std::string> thesis_data_names() {
  std::vector<std::string> names;
  for (const auto& f : detail::embedded_thesis_files()) names.emplace_back(f.name);
  return names;
}

std::string thesis_data(const std::string& name) {
  for (const auto& f : detail::embedded_thesis_files())
    if (name == f.name) return f.json;
  throw InputError(fmt::format("thesis table '{}' is unknown: expected one of {}", name,
                               fmt::join(thesis_data_names(), ", ")));
}

ThesisOptimum thesis_spatial_optimum(int target_index) {
  if (target_index < 1 || target_index > 3)
    throw InputError(fmt::format("target index {} has no table 8.2 optimum: expected 1, 2 or 3", target_index));
  const auto row = nlohmann::json::parse(thesis_data("table_8_2")).at("targets").at(std::to_string(target_index));
  const auto p = row.at("params").get<std::vector<double>>();
  ThesisOptimum o;
  o.params = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  o.L_star = row.at("L_star").get<double>();
  return o;
}

}  // namespace whip
