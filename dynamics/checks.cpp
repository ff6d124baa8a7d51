#include "dynamics/checks.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip::detail {

void throw_size(const char* algorithm, const char* argument, Eigen::Index size, const char* expected,
                int expected_size) {
  throw InputError(fmt::format("{}: {} has size {}: expected {} = {}", algorithm, argument, size, expected,
                               expected_size));
}

void throw_data(const char* algorithm, const Model& model, const Data& data) {
  throw InputError(fmt::format("{}: data was made for another model (nv = {}): expected Data(model) of this "
                               "model (nv = {}, {} general hinges, {})",
                               algorithm, data.nv, model.nv, model.general_joints,
                               model.planar ? "planar" : "spatial"));
}

}  // namespace whip::detail
