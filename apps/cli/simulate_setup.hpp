// `whip simulate`'s options and the pieces of its run that read them: the
// initial state (--angle, --q), the pivot excitation of eq. 4.1 and the
// settings text hashed into the CSV's provenance.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "apps/cli/integrator_options.hpp"
#include "apps/cli/model_options.hpp"
#include "core/model.hpp"
#include "integrators/inputs.hpp"
#include "integrators/simulation.hpp"

namespace whip::cli {

struct SimulateOptions {
  ModelOptions model;
  IntegratorCliOptions integrator;
  std::optional<double> angle;
  std::string q, qd;
  double duration = 0.0;
  double sample_rate = SimulationOptions{}.sample_rate;
  std::optional<double> amplitude;
  std::optional<double> start, width;  // eq. 4.1's t0 and w (defaults 1.5 and 0.1), only with --amplitude
  std::string out;
  bool json = false;
  bool quiet = false;
};

// The initial configuration: --q, or the straight chain rotated by --angle, or the neutral one.
Eigen::VectorXd initial_angles(const SimulateOptions& o, const Model& model);
// --amplitude A [--start t0] [--width w]: eq. 4.1's pivot excitation, off (null) without A.
std::shared_ptr<BaseMotion> pivot_excitation(const SimulateOptions& o);
// What the samples depend on (not the output path, --quiet or the option order): the provenance hash.
std::string simulate_settings(const SimulateOptions& o, const Model& model, const IntegratorOptions& io,
                              const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0);

}  // namespace whip::cli
