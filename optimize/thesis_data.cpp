#include "optimize/thesis_data.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "optimize/result_json.hpp"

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

std::vector<ThesisOptimum> thesis_optima() {
  std::vector<ThesisOptimum> out;
  const nlohmann::json doc = nlohmann::json::parse(thesis_data("optima"));
  for (const auto& j : doc.at("optima")) out.push_back(thesis_optimum_from_json(j));
  return out;
}

ThesisOptimum thesis_optimum(const std::string& task, const std::string& whip, int target) {
  std::vector<std::string> known;
  for (const ThesisOptimum& o : thesis_optima()) {
    if (o.task == task && o.whip == whip && o.target == target) return o;
    known.push_back(fmt::format("{} {} target {}", o.task, o.whip, o.target));
  }
  throw InputError(fmt::format("the thesis has no optimum for the {} task with the {} whip at target {}: expected one "
                               "of {}",
                               task, whip, target, fmt::join(known, ", ")));
}

ThesisOptimum thesis_spatial_optimum(int target_index) {
  if (target_index < 1 || target_index > 3)
    throw InputError(fmt::format("target index {} has no table 8.2 optimum: expected 1, 2 or 3", target_index));
  return thesis_optimum("spatial", "fitted", target_index);
}

}  // namespace whip
