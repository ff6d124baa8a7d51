#include "optimize/movement.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/size_budget.hpp"

namespace whip {
namespace {

Eigen::VectorXd to_vector(const nlohmann::json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

MovementFamily parse_movement_family(const std::string& name) {
  if (name == "single") return MovementFamily::single;
  if (name == "two") return MovementFamily::two;
  if (name == "oscillation") return MovementFamily::oscillation;
  throw InputError(fmt::format("movement '{}' is unknown: expected single, two or oscillation", name));
}

const char* to_string(MovementFamily family) {
  switch (family) {
    case MovementFamily::single: return "single";
    case MovementFamily::two: return "two";
    case MovementFamily::oscillation: return "oscillation";
  }
  return "?";
}

std::vector<std::string> movement_family_names() { return {"single", "two", "oscillation"}; }

std::string movement_data(const std::string& name) {
  std::vector<std::string> known;
  for (const auto& f : detail::embedded_movement_files()) {
    if (name == f.name) return f.json;
    known.emplace_back(f.name);
  }
  throw InputError(fmt::format("movement data '{}' is unknown: expected one of {}", name, fmt::join(known, ", ")));
}

MovementSpace movement_space(TaskKind kind, MovementFamily family, int arm_dof) {
  static const nlohmann::json doc = nlohmann::json::parse(movement_data("bounds"));
  const int thesis_arm = kind == TaskKind::planar ? 2 : 4;
  if (arm_dof != 0 && arm_dof != thesis_arm && !(kind == TaskKind::planar && arm_dof == 3))
    throw InputError(fmt::format("the {} task has no movements for a {}-DOF arm: expected {}",
                                 kind == TaskKind::planar ? "planar" : "spatial", arm_dof,
                                 kind == TaskKind::planar ? "2 or 3" : "4"));
  const bool wrist = kind == TaskKind::planar && arm_dof == 3;
  const nlohmann::json& task = doc.at(wrist ? "planar_wrist" : kind == TaskKind::planar ? "planar" : "spatial");
  const nlohmann::json& f = task.at(to_string(family));
  MovementSpace s{kind, family, f.at("names").get<std::vector<std::string>>(), to_vector(f.at("lower")),
                  to_vector(f.at("upper")), to_vector(task.at("joint_range").at("lower")),
                  to_vector(task.at("joint_range").at("upper"))};
  if (s.lower.size() != s.size() || s.upper.size() != s.size())
    throw InputError(fmt::format("data/movements/bounds.json: {} {} has {} names but {} / {} bounds", to_string(family),
                                 kind == TaskKind::planar ? "planar" : "spatial", s.size(), s.lower.size(),
                                 s.upper.size()));
  return s;
}

void MovementSpace::check(const Eigen::VectorXd& p) const {
  if (p.size() != size())
    throw InputError(fmt::format("{} parameters given: the {} movement of the {} task expects {} ({})", p.size(),
                                 to_string(family), kind == TaskKind::planar ? "planar" : "spatial", size(),
                                 fmt::join(names, ", ")));
  if (!p.allFinite()) throw InputError("a movement parameter is not finite: expected finite numbers");
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (!(std::abs(p[i]) <= max_movement_value))
      throw InputError(fmt::format("{} = {}: expected |{}| <= {:g} (rad or s)", names[static_cast<std::size_t>(i)],
                                   p[i], names[static_cast<std::size_t>(i)], max_movement_value));
  const int n = arm_dof();
  auto positive = [&](int i) {
    if (!(p[i] > 0.0)) throw InputError(fmt::format("{} = {}: expected a duration > 0", names[i], p[i]));
  };
  switch (family) {
    case MovementFamily::single: positive(2 * n); break;
    case MovementFamily::two: {
      positive(3 * n);
      if (!(p[3 * n + 1] >= 0.0))
        throw InputError(fmt::format("b2_frac = {}: expected a second onset >= 0", p[3 * n + 1]));
      const double d2 = p[3 * n] * (1.0 - p[3 * n + 1]) + p[3 * n + 2];
      if (!(d2 > 0.0))
        throw InputError(fmt::format("D2 = D1 (1 - b2_frac) + D2_extra = {}: expected a duration > 0", d2));
      break;
    }
    case MovementFamily::oscillation: positive(2 * n); break;
  }
}

ZeroTorqueTrajectory MovementSpace::trajectory(const Eigen::VectorXd& p, double t0) const {
  check(p);
  const int n = arm_dof();
  const Eigen::VectorXd phi_i = p.head(n);
  switch (family) {
    case MovementFamily::single:  // eq. 7.5
      return ZeroTorqueTrajectory::discrete(phi_i, p.segment(n, n), t0, p[2 * n]);
    case MovementFamily::two: {  // eq. 2.2, m = 2
      const Eigen::VectorXd phi_m = p.segment(n, n), phi_f = p.segment(2 * n, n);
      const double d1 = p[3 * n], b2 = p[3 * n + 1] * d1, d2 = d1 - b2 + p[3 * n + 2];
      return ZeroTorqueTrajectory(phi_i, {Submovement{phi_m - phi_i, t0, d1}, Submovement{phi_f - phi_m, t0 + b2, d2}});
    }
    case MovementFamily::oscillation: {
      const double d = p[2 * n];
      WindowedOscillation o{p.segment(2 * n + 1, n), p[3 * n + 1], p[3 * n + 2], t0, d};
      return ZeroTorqueTrajectory(phi_i, {Submovement{p.segment(n, n) - phi_i, t0, d}}, {o});
    }
  }
  throw InputError("unknown movement family");
}

double MovementSpace::end_time(const Eigen::VectorXd& p, double t0) const {
  const std::vector<double> b = trajectory(p, t0).breakpoints();
  return b.empty() ? t0 : *std::max_element(b.begin(), b.end());
}

Eigen::VectorXd with_wrist(const Eigen::VectorXd& p, double wrist_i, double wrist_f) {
  if (p.size() != 5)
    throw InputError(fmt::format("{} parameters given: expected the planar single movement's 5 "
                                 "(phi_1i, phi_2i, phi_1f, phi_2f, D)",
                                 p.size()));
  Eigen::VectorXd w(7);
  w << p[0], p[1], wrist_i, p[2], p[3], wrist_f, p[4];
  return w;
}

double joint_range_violation(const ZeroTorqueTrajectory& trajectory, const Eigen::VectorXd& lower,
                             const Eigen::VectorXd& upper, double t_begin, double t_end, double dt) {
  Eigen::VectorXd phi(trajectory.dim()), phid(trajectory.dim());
  double worst = 0.0;
  const long n = std::max(1L, static_cast<long>(std::ceil((t_end - t_begin) / dt)));
  for (long k = 0; k <= n; ++k) {
    const double t = k == n ? t_end : t_begin + static_cast<double>(k) * dt;
    trajectory.evaluate(t, phi, phid);
    worst = std::max({worst, (lower - phi).maxCoeff(), (phi - upper).maxCoeff()});
  }
  return worst;
}

}  // namespace whip
