#include "optimize/thesis_data.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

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

}  // namespace whip
