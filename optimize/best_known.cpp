#include "optimize/best_known.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "optimize/movement.hpp"

namespace whip {

std::vector<BestKnown> best_known_results() {
  const nlohmann::json doc = nlohmann::json::parse(movement_data("best_known"));
  std::vector<BestKnown> out;
  for (const auto& j : doc.at("results")) {
    BestKnown b;
    b.task = j.at("task").get<std::string>();
    b.whip = j.at("whip").get<std::string>();
    b.target = j.value("target", 1);
    b.movement = j.at("movement").get<std::string>();
    b.params = j.at("params").get<std::vector<double>>();
    b.L_star = j.at("L_star").get<double>();
    b.L_star_continuous = j.value("L_star_continuous", b.L_star);
    b.L_star_half_step = j.value("L_star_half_step", b.L_star);
    const auto number = [&j](const char* key) {
      return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : std::nan("");
    };
    b.L_star_cvode = number("L_star_cvode");
    b.L_star_converged = number("L_star_converged");
    b.L_star_r001 = number("L_star_r001");
    b.L_star_r002 = number("L_star_r002");
    b.L_star_mujoco_contacts = number("L_star_mujoco_contacts");
    b.converged = j.value("converged", false);
    b.evaluations = j.value("evaluations", 0);
    b.method = j.value("method", std::string());
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace whip
