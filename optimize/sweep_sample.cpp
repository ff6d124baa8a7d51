#include "optimize/sweep_sample.hpp"

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace whip {

SampleKind parse_sample_kind(const std::string& name) {
  if (name == "grid") return SampleKind::grid;
  if (name == "lhs") return SampleKind::latin_hypercube;
  if (name == "random") return SampleKind::random;
  throw InputError(fmt::format("sample kind '{}' is unknown: expected grid, lhs or random", name));
}

const char* to_string(SampleKind kind) {
  switch (kind) {
    case SampleKind::grid: return "grid";
    case SampleKind::latin_hypercube: return "lhs";
    case SampleKind::random: return "random";
  }
  return "?";
}

namespace {

void validate(const std::vector<SweepParameter>& parameters, const SweepSample& sample) {
  if (parameters.empty()) throw InputError("parameters: expected at least one swept parameter");
  for (const SweepParameter& p : parameters) {
    if (!std::isfinite(p.from) || !std::isfinite(p.to) || p.from > p.to)
      throw InputError(fmt::format("parameter '{}' range [{}, {}]: expected finite from <= to", p.name, p.from, p.to));
    if (p.log && !(p.from > 0.0))
      throw InputError(fmt::format("parameter '{}' from {}: expected > 0 for log spacing", p.name, p.from));
    if (sample.kind == SampleKind::grid && p.count < 1)
      throw InputError(fmt::format("parameter '{}' count {}: expected an integer >= 1 (grid values)", p.name, p.count));
    if (sample.kind == SampleKind::grid && p.count > 1 && p.from == p.to)
      throw InputError(fmt::format("parameter '{}' range [{}, {}] is empty: expected from < to for {} values", p.name,
                                   p.from, p.to, p.count));
  }
  if (sample.kind != SampleKind::grid && sample.count < 1)
    throw InputError(fmt::format("sample count {}: expected an integer >= 1", sample.count));
  constexpr double limit = 1e8;
  double n = 1;
  for (const SweepParameter& p : parameters) n *= sample.kind == SampleKind::grid ? p.count : 1;
  if (n > limit) throw InputError(fmt::format("the grid has {:g} points: expected at most {:g}", n, limit));
}

// The value a fraction t in [0, 1] along the parameter's range: linear, or geometric (log spacing).
double along(const SweepParameter& p, double t) {
  if (p.log) return t == 1.0 ? p.to : p.from * std::pow(p.to / p.from, t);
  return p.from + (p.to - p.from) * t;
}

double grid_value(const SweepParameter& p, long k) {
  return p.count == 1 ? p.from : along(p, static_cast<double>(k) / (p.count - 1));
}

// A permutation of 0..n-1 (Fisher-Yates) from the stream (seed, parameter j).
std::vector<long> strata(std::uint64_t seed, long n, std::size_t j) {
  std::vector<long> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0L);
  KeyedRandom r(seed ^ 0x4c48535374726174ULL, static_cast<std::uint64_t>(j));
  for (long i = n - 1; i > 0; --i) {
    const auto k = static_cast<long>(r.next() % static_cast<std::uint64_t>(i + 1));
    std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(k)]);
  }
  return perm;
}

}  // namespace

SweepPlan::SweepPlan(std::vector<SweepParameter> parameters, SweepSample sample)
    : parameters_(std::move(parameters)), sample_(sample) {
  validate(parameters_, sample_);
  size_ = 1;
  if (sample_.kind == SampleKind::grid)
    for (const SweepParameter& p : parameters_) size_ *= p.count;
  else
    size_ = sample_.count;
  if (sample_.kind == SampleKind::latin_hypercube)
    for (std::size_t j = 0; j < parameters_.size(); ++j) strata_.push_back(strata(sample_.seed, size_, j));
}

Eigen::VectorXd SweepPlan::point(long index) const {
  const auto d = static_cast<Eigen::Index>(parameters_.size());
  Eigen::VectorXd x(d);
  if (sample_.kind == SampleKind::grid) {
    long rest = index;
    for (Eigen::Index j = d - 1; j >= 0; --j) {  // the last parameter varies fastest
      const SweepParameter& p = parameters_[static_cast<std::size_t>(j)];
      x[j] = grid_value(p, rest % p.count);
      rest /= p.count;
    }
    return x;
  }
  KeyedRandom r(sample_.seed, static_cast<std::uint64_t>(index));
  for (Eigen::Index j = 0; j < d; ++j) {
    const SweepParameter& p = parameters_[static_cast<std::size_t>(j)];
    double u = r.uniform();
    if (sample_.kind == SampleKind::latin_hypercube)
      u = (static_cast<double>(strata_[static_cast<std::size_t>(j)][static_cast<std::size_t>(index)]) + u) /
          static_cast<double>(size_);
    x[j] = along(p, u);
  }
  return x;
}

KeyedRandom::KeyedRandom(std::uint64_t seed, std::uint64_t stream) : state_(seed) {
  state_ = next() ^ (stream * 0xD1B54A32D192ED03ULL);
  next();
}

std::uint64_t KeyedRandom::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double KeyedRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double KeyedRandom::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
}

}  // namespace whip
