#include "apps/studies/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/taper.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::studies {
namespace {

using nlohmann::json;

const std::vector<std::string> kModelParameters = {"gains_scale", "stiffness_scale", "stiffness", "damping", "mass", "taper"};

// Field access that names the field on every error.
class Fields {
 public:
  Fields(const json& j, std::string where, std::string source) : j_(j), where_(std::move(where)), source_(std::move(source)) {
    if (!j_.is_object()) fail("", "expected a JSON object");
  }
  void allow(const std::set<std::string>& names) const {
    for (const auto& [k, v] : j_.items())
      if (!names.count(k))
        fail(k, fmt::format("is unknown: expected one of {}", fmt::join(std::vector<std::string>(names.begin(), names.end()), ", ")));
  }
  bool has(const std::string& k) const { return j_.contains(k); }
  const json& at(const std::string& k) const {
    if (!has(k)) fail(k, "is missing");
    return j_.at(k);
  }
  double number(const std::string& k) const {
    const json& v = at(k);
    if (!v.is_number()) fail(k, fmt::format("{}: expected a number", v.dump()));
    return v.get<double>();
  }
  double number(const std::string& k, double fallback) const { return has(k) ? number(k) : fallback; }
  long integer(const std::string& k, long fallback) const {
    if (!has(k)) return fallback;
    const json& v = at(k);
    if (!v.is_number_integer()) fail(k, fmt::format("{}: expected an integer", v.dump()));
    return v.get<long>();
  }
  std::string text(const std::string& k, const std::string& fallback) const {
    if (!has(k)) return fallback;
    const json& v = at(k);
    if (!v.is_string()) fail(k, fmt::format("{}: expected a string", v.dump()));
    return v.get<std::string>();
  }
  [[noreturn]] void fail(const std::string& k, const std::string& what) const {
    const std::string field = k.empty() ? where_ : (where_.empty() ? k : where_ + "." + k);
    throw InputError(fmt::format("{}: field '{}' {}", source_, field.empty() ? "(top level)" : field, what));
  }
  const std::string& source() const { return source_; }

 private:
  const json& j_;
  std::string where_, source_;
};

// A named choice parsed by `parse`, its error naming the field.
template <class Parse>
auto parse_field(const Fields& f, const std::string& field, const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const InputError& e) {
    f.fail(field, e.what());
  }
}

void parse_task(const Fields& f, SweepSpec& s) {
  f.allow({"task", "whip", "target_index", "movement", "duration", "t0", "integrator", "dt",
           "taper_stiffness", "shoulder"});
  const std::string kind = f.text("task", "planar");
  s.task.kind = parse_task_kind(kind);
  s.whip = f.text("whip", "fitted");
  s.task.model = preset_task_model(s.whip, s.task.kind);
  if (f.has("shoulder") && s.task.kind != TaskKind::spatial)
    f.fail("shoulder", "is the spatial arm's: expected \"task\": \"spatial\" with it (no effect otherwise)");
  s.task.model.arm_spec.shoulder = parse_field(f, "shoulder", f.text("shoulder", "angles"), parse_shoulder);
  s.task.target_index = static_cast<int>(f.integer("target_index", 1));
  s.task.movement = parse_movement_family(f.text("movement", "single"));
  s.task.duration = f.number("duration", 3.0);
  s.task.activation_time = f.number("t0", 0.1);
  s.task.integrator.kind = parse_integrator(f.text("integrator", "semi-implicit-euler"));
  s.task.integrator.dt = f.number("dt", 1e-4);
  s.task.integrator.validate();
  s.taper_stiffness = parse_field(f, "taper_stiffness", f.text("taper_stiffness", "uniform"), parse_taper_stiffness);
}

Eigen::VectorXd parse_base(const json* base, const SweepSpec& s, const MovementSpace& space, const Fields& f) {
  const std::string name = base && base->is_string() ? base->get<std::string>() : (base ? "" : "midpoint");
  if (name == "midpoint") return 0.5 * (space.lower + space.upper);
  if (name == "thesis") {
    if (space.family != MovementFamily::single) f.fail("base", "'thesis': expected movement single (the thesis's optima)");
    return thesis_optimum(to_string(s.task.kind), s.whip, s.task.target_index).params_vector();
  }
  if (!base->is_array() || static_cast<int>(base->size()) != space.size())
    f.fail("base", fmt::format("{}: expected 'thesis', 'midpoint' or {} numbers ({})", base->dump(), space.size(),
                               fmt::join(space.names, ",")));
  Eigen::VectorXd x(space.size());
  for (int i = 0; i < space.size(); ++i) {
    if (!(*base)[static_cast<std::size_t>(i)].is_number()) f.fail("base", fmt::format("item {}: expected a number", i + 1));
    x[i] = (*base)[static_cast<std::size_t>(i)].get<double>();
  }
  return x;
}

// "polish": {"algorithm": "bobyqa", "evals": N[, "starts": K]}: minimize_and_polish's local phase.
void parse_polish(const Fields& f, SweepSpec& s) {
  f.allow({"algorithm", "evals", "starts"});
  s.polish.algorithm = f.text("algorithm", "");
  if (s.polish.algorithm.empty()) f.at("algorithm");
  const long evals = f.integer("evals", 0);
  if (evals < 1) f.fail("evals", fmt::format("{}: expected an integer >= 1 (the local evaluation budget)", evals));
  s.polish.evaluations = static_cast<int>(evals);
  s.polish.starts = static_cast<int>(f.integer("starts", 1));
  try {
    s.polish.validate();
  } catch (const InputError& e) {
    f.fail("", e.what());
  }
}

void parse_parameters(const json& list, SweepSpec& s, const Fields& top) {
  if (!list.is_array() || list.empty()) top.fail("parameters", "expected a non-empty list of {name, from, to[, count]}");
  const std::vector<std::string> allowed = sweepable_parameters(s);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Fields f(list[i], fmt::format("parameters[{}]", i), top.source());
    f.allow({"name", "from", "to", "count", "spacing"});
    SweepParameter p;
    p.name = f.text("name", "");
    if (p.name.empty()) f.at("name");
    if (std::find(allowed.begin(), allowed.end(), p.name) == allowed.end())
      f.fail("name", fmt::format("'{}' is unknown: expected one of {}", p.name, fmt::join(allowed, ", ")));
    if (!seen.insert(p.name).second) f.fail("name", fmt::format("'{}' is swept twice", p.name));
    p.from = f.number("from");
    p.to = f.number("to");
    const bool grid = s.sample.kind == SampleKind::grid;
    if (grid && !f.has("count")) f.fail("count", "is missing (a grid needs it)");
    const long count = f.integer("count", 0);
    if (grid && count < 1) f.fail("count", fmt::format("{}: expected an integer >= 1", count));
    p.count = static_cast<int>(count);
    const std::string spacing = f.text("spacing", "linear");
    if (spacing != "linear" && spacing != "log")
      f.fail("spacing", fmt::format("'{}': expected linear or log", spacing));
    p.log = spacing == "log";
    if (p.log && !(p.from > 0.0)) f.fail("from", fmt::format("{}: expected > 0 for log spacing", p.from));
    s.parameters.push_back(p);
  }
}

// Every point a valid model: masses, the taper and the gains scale > 0; k, b and noise >= 0.
void check_physical_ranges(const std::vector<SweepParameter>& parameters, const std::string& source) {
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const SweepParameter& p = parameters[i];
    const bool positive = p.name == "mass" || p.name == "taper" || p.name == "gains_scale" || p.name == "stiffness_scale";
    const bool non_negative = p.name == "stiffness" || p.name == "damping" || p.name == "noise" ||
                              p.name == "noise_duration";
    if ((positive && !(p.from > 0.0)) || (non_negative && !(p.from >= 0.0)))
      throw InputError(fmt::format("{}: field 'parameters[{}].from' {}: expected {} 0 for {}", source, i, p.from,
                                   positive ? ">" : ">=", p.name));
  }
}

}  // namespace

DampingRule parse_damping_rule(const std::string& name) {
  if (name == "proportional") return DampingRule::proportional;
  if (name == "constant-ratio") return DampingRule::constant_ratio;
  throw InputError(fmt::format("damping rule '{}': expected proportional or constant-ratio", name));
}

double damping_scale(DampingRule rule, double c) { return rule == DampingRule::proportional ? c : std::sqrt(c); }

std::vector<std::string> sweepable_parameters(const SweepSpec& s) {
  std::vector<std::string> names = kModelParameters;
  if (s.point == SweepPointKind::evaluate) {  // an optimisation searches the movement itself
    const MovementSpace space = movement_space(s.task.kind, s.task.movement);
    names.insert(names.begin(), space.names.begin(), space.names.end());
    names.emplace_back("noise");
    names.emplace_back("noise_duration");
    names.emplace_back("draw");
  }
  return names;
}

SweepSpec parse_sweep_spec(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON ({}): expected a sweep spec (docs/sweeps.md)", source, e.what()));
  }
  const Fields f(j, "", source);
  f.allow({"description", "task", "point", "base", "optimizer", "sample", "parameters", "seed", "damping_rule"});
  SweepSpec s;
  parse_task(Fields(f.at("task"), "task", source), s);
  const std::string point = f.text("point", "evaluate");
  if (point != "evaluate" && point != "optimize") f.fail("point", fmt::format("'{}': expected evaluate or optimize", point));
  s.point = point == "optimize" ? SweepPointKind::optimize : SweepPointKind::evaluate;
  const MovementSpace space = movement_space(s.task.kind, s.task.movement);
  s.base = parse_base(f.has("base") ? &f.at("base") : nullptr, s, space, f);
  if (f.has("optimizer")) {
    const Fields o(f.at("optimizer"), "optimizer", source);
    o.allow({"algorithm", "evals", "seed", "objective", "polish"});
    s.optimizer.algorithm = o.text("algorithm", s.optimizer.algorithm);
    s.optimizer.max_evaluations = static_cast<int>(o.integer("evals", s.optimizer.max_evaluations));
    s.optimizer.seed = static_cast<unsigned>(o.integer("seed", 0));
    s.optimizer.validate();
    s.task.objective = parse_field(o, "objective", o.text("objective", "L-star"), parse_task_objective);
    if (o.has("polish")) parse_polish(Fields(o.at("polish"), "optimizer.polish", source), s);
  }
  if (f.has("sample")) {
    const Fields o(f.at("sample"), "sample", source);
    o.allow({"kind", "count", "seed"});
    s.sample.kind = parse_sample_kind(o.text("kind", "grid"));
    s.sample.count = static_cast<int>(o.integer("count", 0));
    s.sample.seed = static_cast<std::uint64_t>(o.integer("seed", 0));
  }
  const long seed = f.integer("seed", 0);
  if (seed < 0) f.fail("seed", fmt::format("{}: expected an integer >= 0", seed));
  s.seed = static_cast<std::uint64_t>(seed);
  parse_parameters(f.at("parameters"), s, f);
  try {
    SweepPlan(s.parameters, s.sample);  // the ranges and counts
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  check_physical_ranges(s.parameters, source);
  if (f.has("damping_rule")) {  // only where it acts
    try {
      s.damping_rule = parse_damping_rule(f.text("damping_rule", ""));
    } catch (const InputError& e) {
      f.fail("damping_rule", e.what());
    }
    if (std::none_of(s.parameters.begin(), s.parameters.end(), [](const SweepParameter& p) { return p.name == "stiffness_scale"; }))
      f.fail("damping_rule", "is given but no parameter is stiffness_scale: expected it only with stiffness_scale");
  }
  j.erase("description");
  s.canonical = j.dump();
  return s;
}

SweepSpec load_sweep_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("sweep spec '{}' cannot be read: expected a JSON file (docs/sweeps.md)", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_sweep_spec(ss.str(), fmt::format("'{}'", path));
}

}  // namespace whip::studies
