// A file of dynamics/ that includes a header of a higher layer (optimize/).
// Compiled against the dynamics target's include folder (build/layers/dynamics,
// cmake/WhipLayers.cmake) it must not compile: ctest layer_violation.
// With WHIP_LAYER_ALLOWED it includes only what dynamics/ may, and compiles
// (ctest layer_allowed: the failure above is the include, nothing else).
#include "dynamics/aba.hpp"
#ifndef WHIP_LAYER_ALLOWED
#include "optimize/whip_task.hpp"
#endif

namespace whip {
int layer_probe() { return Model::singular_pivot_ratio > 0.0 ? 1 : 0; }
}  // namespace whip
