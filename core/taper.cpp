#include "core/taper.hpp"

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/checked_number.hpp"
#include "core/error.hpp"

namespace whip {

TaperStiffness parse_taper_stiffness(const std::string& name) {
  if (name == "uniform") return TaperStiffness::uniform;
  if (name == "mass-scaled") return TaperStiffness::mass_scaled;
  throw InputError(fmt::format("taper stiffness rule '{}': expected uniform or mass-scaled", name));
}

const char* to_string(TaperStiffness rule) { return rule == TaperStiffness::uniform ? "uniform" : "mass-scaled"; }

WhipSpec tapered_whip(const WhipSpec& base, double taper, TaperStiffness rule) {
  check_positive(taper, "taper");
  base.validate();
  WhipSpec w = base;
  const std::size_t n = base.mass.size();
  std::vector<double> weight(n, 1.0);
  for (std::size_t i = 0; i < n && n > 1; ++i)
    weight[i] = std::pow(taper, static_cast<double>(i) / static_cast<double>(n - 1));
  const double scale = base.total_mass() / std::accumulate(weight.begin(), weight.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    w.mass[i] = scale * weight[i];
    if (rule == TaperStiffness::mass_scaled) {
      const double r = w.mass[i] / base.mass[i];
      w.stiffness[i] = base.stiffness[i] * r;
      w.damping[i] = base.damping[i] * r;
    }
  }
  w.validate();
  return w;
}

}  // namespace whip
