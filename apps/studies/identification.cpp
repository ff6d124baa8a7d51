#include "apps/studies/identification.hpp"

#include "core/error.hpp"
#include "dynamics/linearization.hpp"

namespace whip::studies {

std::vector<Identification> run_identification(const IdentificationOptions& o) {
  std::vector<Identification> out;
  for (int n : o.node_counts) {
    ModalFitTarget t = o.target;
    t.nodes = n;
    try {
      out.push_back({n, fit_lowest_mode(t)});
    } catch (const LinearizationError& e) {
      throw NumericalError(e.what());
    }
  }
  return out;
}

}  // namespace whip::studies
