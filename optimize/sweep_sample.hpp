// The points of a sweep (the sweep runner, apps/studies/sweep_study.hpp): a
// grid, a Latin hypercube or a seeded random sample over named parameters.
// Every random number comes from a stream keyed by (seed, point index), so a
// point is the same however the points are split over threads or ranks.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip {

struct SweepParameter {
  std::string name;
  double from = 0.0, to = 0.0;  // the range, both ends included (from <= to)
  int count = 0;                // grid: the number of values (>= 1); ignored by the samples
  bool log = false;             // log spacing: geometric grid values, log-uniform samples (from > 0)
};

enum class SampleKind { grid, latin_hypercube, random };
SampleKind parse_sample_kind(const std::string& name);  // "grid", "lhs", "random"
const char* to_string(SampleKind kind);

struct SweepSample {
  SampleKind kind = SampleKind::grid;
  int count = 0;           // lhs, random: the number of points (>= 1)
  std::uint64_t seed = 0;  // lhs, random
};

// The points of a sweep, fixed at construction: the same on every rank.
class SweepPlan {
 public:
  // Throws InputError naming the parameter (an empty or reversed range, a bad
  // count) or the sample's count.
  SweepPlan(std::vector<SweepParameter> parameters, SweepSample sample);
  // The number of points: the product of the grid counts, or the sample's count.
  long size() const { return size_; }
  // Point `index`'s values, in the parameters' order. Grid: the first parameter
  // varies slowest; value k of n is from + (to - from) k / (n - 1). Samples:
  // from + (to - from) u, u from the stream (seed, index); a Latin hypercube
  // puts u in the point's stratum, (s + u) / n, s a permutation per parameter.
  // A log-spaced parameter takes from (to / from)^t for the same fraction t.
  Eigen::VectorXd point(long index) const;
  const std::vector<SweepParameter>& parameters() const { return parameters_; }
  const SweepSample& sample() const { return sample_; }

 private:
  std::vector<SweepParameter> parameters_;
  SweepSample sample_;
  long size_ = 0;
  std::vector<std::vector<long>> strata_;  // Latin hypercube: per parameter, point -> stratum
};

// A random stream keyed by (seed, stream): splitmix64 (Steele, Lea and Flood
// 2014), portable, so the same numbers on every machine and standard library.
class KeyedRandom {
 public:
  KeyedRandom(std::uint64_t seed, std::uint64_t stream);
  std::uint64_t next();
  double uniform();  // [0, 1), 53 bits
  double normal();   // standard normal, Box-Muller

 private:
  std::uint64_t state_;
};

}  // namespace whip
