// The k, b identification of thesis ch. 6 (`whip fit`, table 6.1): a uniform
// whip's joint stiffness k and damping b from its lowest mode's measured
// frequency and decay time, for one node count or a sweep of them
// (optimize/signal/modal_fit.hpp fits one).
#pragma once
#include <vector>

#include "optimize/signal/modal_fit.hpp"

namespace whip::studies {

struct IdentificationOptions {
  ModalFitTarget target;         // its `nodes` is replaced by each of node_counts
  std::vector<int> node_counts;  // one or more N
};

struct Identification {
  int nodes = 0;
  ModalFitResult fit;
};

// Throws InputError (bad target) and NumericalError (the linearisation
// failed). A fit without a solution is reported (fit.converged = false).
std::vector<Identification> run_identification(const IdentificationOptions& options);

}  // namespace whip::studies
