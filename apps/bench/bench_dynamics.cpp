// ABA, RNEA and CRBA cost per DOF, arm attached, against the general 6-D
// baseline (apps/bench/baseline.cpp) in the same run. Reported as ns/DOF
// through the "ns_per_dof" counter (inverted rate). BM_aba_one_general: the
// spatial model with J2 tilted off the coordinate axes (one general hinge).
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "apps/bench/baseline.hpp"
#include "core/builders.hpp"
#include "core/presets.hpp"
#include "core/model_builder.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/rnea.hpp"

namespace {

using namespace whip;

struct Fixture {
  Model model;
  Data data;
  Eigen::VectorXd q, qd, tau;
  explicit Fixture(int nodes, bool spatial, bool one_general = false)
      : model(make(nodes, spatial, one_general)), data(model), q(model.nv), qd(model.nv), tau(model.nv) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int i = 0; i < model.nv; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      tau[i] = 0.1 * u(rng);
    }
  }
  static Model make(int nodes, bool spatial, bool one_general) {
    WhipSpec w = preset("fitted").whip;  // the fitted whip's node, `nodes` times
    for (auto* v : {&w.length, &w.mass, &w.stiffness, &w.damping}) v->assign(static_cast<std::size_t>(nodes), v->front());
    w.spatial = spatial;
    w.node_radius = spatial ? default_spatial_node_radius : 0.0;
    const Model m = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
    if (!one_general) return m;
    ModelBuilder b(m);
    b.set_axis(1, Vec3(-std::cos(0.3), 0.0, std::sin(0.3)));  // J2 off the axes
    return b.build();
  }
};

void report(benchmark::State& state, int dof) {
  state.counters["dof"] = dof;
  state.counters["ns_per_dof"] =
      benchmark::Counter(static_cast<double>(dof) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

template <bool Spatial>
void BM_aba(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  for (auto _ : state) {
    benchmark::DoNotOptimize(aba(f.model, f.data, f.q, f.qd, f.tau));
    benchmark::DoNotOptimize(f.data.qdd.data());
  }
  report(state, f.model.nv);
}

template <bool Spatial>
void BM_rnea(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  for (auto _ : state) benchmark::DoNotOptimize(rnea(f.model, f.data, f.q, f.qd, f.tau).data());
  report(state, f.model.nv);
}

template <bool Spatial>
void BM_crba(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  for (auto _ : state) benchmark::DoNotOptimize(crba(f.model, f.data, f.q).data());
  report(state, f.model.nv);
}

void BM_aba_one_general(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), true, true);
  for (auto _ : state) {
    benchmark::DoNotOptimize(aba(f.model, f.data, f.q, f.qd, f.tau));
    benchmark::DoNotOptimize(f.data.qdd.data());
  }
  report(state, f.model.nv);
}

// The general 6-D baseline on the same models: what the joint traits save.
template <bool Spatial>
void BM_aba_baseline(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  baseline::Scratch s(f.model);
  for (auto _ : state) {
    benchmark::DoNotOptimize(baseline::aba(f.model, s, f.q, f.qd, f.tau));
    benchmark::DoNotOptimize(s.qdd.data());
  }
  report(state, f.model.nv);
}

template <bool Spatial>
void BM_rnea_baseline(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  baseline::Scratch s(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(baseline::rnea(f.model, s, f.q, f.qd, f.tau).data());
  report(state, f.model.nv);
}

template <bool Spatial>
void BM_crba_baseline(benchmark::State& state) {
  Fixture f(static_cast<int>(state.range(0)), Spatial);
  baseline::Scratch s(f.model);
  for (auto _ : state) benchmark::DoNotOptimize(baseline::crba(f.model, s, f.q).data());
  report(state, f.model.nv);
}

#define WHIP_PLANAR_SIZES ->Arg(5)->Arg(10)->Arg(25)->Arg(50)->Arg(100)->Arg(200)
#define WHIP_SPATIAL_SIZES ->Arg(25)->Arg(50)

BENCHMARK_TEMPLATE(BM_aba, false) WHIP_PLANAR_SIZES;
BENCHMARK_TEMPLATE(BM_aba, true) WHIP_SPATIAL_SIZES;
BENCHMARK(BM_aba_one_general) WHIP_SPATIAL_SIZES;
BENCHMARK_TEMPLATE(BM_aba_baseline, false)->Arg(25);
BENCHMARK_TEMPLATE(BM_aba_baseline, true) WHIP_SPATIAL_SIZES;
BENCHMARK_TEMPLATE(BM_rnea_baseline, false)->Arg(25);
BENCHMARK_TEMPLATE(BM_rnea_baseline, true)->Arg(25);
BENCHMARK_TEMPLATE(BM_crba_baseline, false)->Arg(25);
BENCHMARK_TEMPLATE(BM_crba_baseline, true)->Arg(25);
BENCHMARK_TEMPLATE(BM_rnea, false) WHIP_PLANAR_SIZES;
BENCHMARK_TEMPLATE(BM_rnea, true) WHIP_SPATIAL_SIZES;
BENCHMARK_TEMPLATE(BM_crba, false) WHIP_PLANAR_SIZES;
BENCHMARK_TEMPLATE(BM_crba, true) WHIP_SPATIAL_SIZES;

}  // namespace

BENCHMARK_MAIN();
