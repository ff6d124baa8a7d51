// The model options shared by every `whip` subcommand that needs a model:
//   --whip short|medium|long|fitted  |  --model FILE  |  --nodes N --length L --mass M
//   [--stiffness K] [--damping B] [--spatial] [--node-joint hinge2|direction] [--node-radius R]
//   [--arm none|planar|planar-wrist|spatial] [--shoulder angles|ball] [--taper R] [--taper-stiffness uniform|mass-scaled]
//   [--arm-joints K] [--strict] (MJCF model files, docs/mjcf-import.md)
// Use in a subcommand:
//   add_model_options(*sub, opts->model);          // when registering
//   const whip::Model model = resolve_model(opts->model).build();   // in the callback
#pragma once
#include <optional>
#include <string>

#include "core/presets.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

// What the user gave; an empty optional means "not given".
struct ModelOptions {
  std::optional<std::string> preset;                       // --whip NAME
  std::optional<std::string> model_file;                   // --model FILE
  std::optional<int> nodes;                                // --nodes N
  std::optional<double> length, mass, stiffness, damping;  // per node, same for all nodes
  std::optional<double> node_radius;                       // --node-radius R
  bool spatial = false;                                    // --spatial
  std::optional<std::string> node_joint;                   // --node-joint hinge2|direction
  std::optional<std::string> arm;                          // --arm none|planar|planar-wrist|spatial
  std::optional<std::string> shoulder;                     // --shoulder angles|ball (spatial arm)
  std::optional<int> arm_joints;                           // --arm-joints K (MJCF files)
  bool strict = false;                                     // --strict: MJCF contacts are an error
  // Set by --engine mujoco: MuJoCo runs the file as it is, so its contacts are
  // kept there and the import's dropped-contacts warning does not apply.
  bool file_runs_as_is = false;
  std::optional<double> taper;                             // --taper R: m_N / m_1 at the same total mass
  std::optional<std::string> taper_stiffness;              // --taper-stiffness RULE (core/taper.hpp)
};

// Largest --nodes accepted (protects against runaway allocations).
constexpr int max_nodes = max_whip_nodes;  // core/builders.hpp

// Registers the model options on `app` (in a "Model" group); they write into
// `options`, which must outlive the parse.
void add_model_options(CLI::App& app, ModelOptions& options);

// The model the options describe. Explicit values override the preset's or the
// model file's: --length/--mass/--stiffness/--damping set every node; --nodes
// with a preset or file resizes the whip to N nodes, all with node 1's values.
// --taper then tapers the resulting whip (core/taper.hpp) by --taper-stiffness's rule.
// Throws whip::InputError (one line, naming the value) on bad or missing input.
ModelConfig resolve_model(const ModelOptions& options);

}  // namespace whip::cli
