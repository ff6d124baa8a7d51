// Argument checks of the algorithms (as Pinocchio's): the sizes of q, qd, tau
// and of the Data against the model. A wrong size is an InputError naming the
// argument, never an out-of-bounds read.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"

namespace whip::detail {

[[noreturn]] void throw_size(const char* algorithm, const char* argument, Eigen::Index size, const char* expected,
                             int expected_size);
[[noreturn]] void throw_data(const char* algorithm, const Model& model, const Data& data);

inline void check_size(const char* algorithm, const char* argument, Eigen::Index size, const char* expected,
                       int expected_size) {
  if (size != expected_size) throw_size(algorithm, argument, size, expected, expected_size);
}
inline void check_data(const char* algorithm, const Model& model, const Data& data) {
  const bool planar = model.planar;
  if (data.nv != model.nv || data.body3.size() != (planar ? static_cast<std::size_t>(model.nv) : 0u) ||
      data.body6.size() != (planar ? 0u : static_cast<std::size_t>(model.nv)) ||
      data.general_rotation.size() != (planar ? 0u : static_cast<std::size_t>(model.general_joints)) ||
      data.direction.size() != static_cast<std::size_t>(model.direction_nodes) ||
      data.ball.size() != static_cast<std::size_t>(model.ball_joints))
    throw_data(algorithm, model, data);
}

}  // namespace whip::detail
