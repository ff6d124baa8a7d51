#include "optimize/authors_data.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "optimize/movement.hpp"

namespace whip {
namespace {

const nlohmann::json& authors_doc() {
  static const nlohmann::json doc = nlohmann::json::parse(movement_data("authors"));
  return doc;
}

}  // namespace

Vec3 authors_target(int target_index) {
  for (const auto& t : authors_doc().at("targets"))
    if (t.at("target").get<int>() == target_index) {
      const std::vector<double> p = t.at("position").get<std::vector<double>>();
      return Vec3(p.at(0), p.at(1), p.at(2));
    }
  throw InputError(fmt::format("target index {} is not one of the authors' later targets: expected 4, 5 or 6",
                               target_index));
}

Eigen::VectorXd authors_movement(int target_index) {
  for (const auto& m : authors_doc().at("movements"))
    if (m.at("target").get<int>() == target_index) {
      const std::vector<double> p = m.at("params").get<std::vector<double>>();
      return Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
    }
  throw InputError(fmt::format("target index {} has no movement of the authors: expected 1 to 6", target_index));
}

HitCriterion authors_hit_criterion() {
  const auto& h = authors_doc().at("hit");
  return HitCriterion{h.at("nodes").get<int>(), h.at("radius").get<double>()};
}

}  // namespace whip
