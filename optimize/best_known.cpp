#include "optimize/best_known.hpp"

#include <nlohmann/json.hpp>

#include "optimize/movement.hpp"
#include "optimize/result_json.hpp"

namespace whip {

std::vector<BestKnown> best_known_results() {
  const nlohmann::json doc = nlohmann::json::parse(movement_data("best_known"));
  std::vector<BestKnown> out;
  for (const auto& j : doc.at("results")) out.push_back(best_known_from_json(j));
  return out;
}

}  // namespace whip
