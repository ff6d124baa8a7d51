// The step path allocates nothing: count global operator new calls around the
// dynamics, the controller and the fixed-step integrators after warm-up.
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <new>

#include <catch2/catch.hpp>

#include "control/impedance.hpp"
#include "core/builders.hpp"
#include "core/io/mjcf_contacts.hpp"
#include "core/io/mjcf_import.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/rnea.hpp"
#include "core/presets.hpp"
#include "integrators/integrator.hpp"
#include "tests/fitted_model.hpp"
#include "optimize/whip_task.hpp"

// Every heap allocation of the process is counted, whether it comes through
// operator new or straight from malloc (Eigen's aligned_malloc, std::vector's
// allocator and C libraries all end in malloc, calloc, realloc or
// posix_memalign): the test binary replaces them with counting wrappers around
// glibc's own. Under AddressSanitizer, which owns the allocator, the counter
// is not installed and the counting tests are skipped with a message.
#if defined(__SANITIZE_ADDRESS__)
#define WHIP_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WHIP_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef WHIP_COUNT_ALLOCATIONS
#define WHIP_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if WHIP_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace {
// Allocations made by f().
template <class F>
long allocations_of(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}
}  // namespace

using namespace whip;

TEST_CASE("dynamics and control allocate nothing per step", "[alloc]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  for (bool spatial : {false, true}) {
    WhipSpec w = whip::test::fitted_spec(25);
    w.spatial = spatial;
    w.node_radius = spatial ? default_spatial_node_radius : 0.0;
    const Model model = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
    Data data(model);
    const int arm = model.summary.arm_dof;
    ImpedanceGains gains = spatial ? ImpedanceGains::spatial() : ImpedanceGains::planar();
    Eigen::VectorXd phi_i = Eigen::VectorXd::Constant(arm, 0.1), phi_f = Eigen::VectorXd::Constant(arm, 0.5);
    ImpedanceController controller(model, gains, ZeroTorqueTrajectory::discrete(phi_i, phi_f, 0.1, 0.8), 0.1);
    Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nv, 0.05), qd = Eigen::VectorXd::Constant(model.nv, 0.1);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv), armature = Eigen::VectorXd::Constant(model.nv, 1e-5);
    AbaOptions options;
    options.armature = &armature;
    bool all_ok = true;
    const long before = g_allocations.load();  // no Catch2 assertion inside: it allocates
    for (int k = 0; k < 10; ++k) {
      controller(0.2 + 1e-4 * k, q, qd, tau);
      all_ok = all_ok && aba(model, data, q, qd, tau, options) == Status::ok;
      rnea(model, data, q, qd, data.qdd);
      crba(model, data, q);
      (void)energy(model, data, q, qd);
    }
    const long allocations = g_allocations.load() - before;
    CAPTURE(spatial);
    REQUIRE(all_ok);
    REQUIRE(allocations == 0);
  }
}

// A few hundred steps of every fixed-step scheme (semi-implicit Euler, RK4 and
// the symplectic variational integrator, which refactors its Newton matrix
// every 16 steps) on the fitted whip held by the planar arm, driven by an
// impedance controller through the Inputs torque callback, through step() and
// advance_to(), after the first steps.
TEST_CASE("fixed-step integrators allocate nothing per step", "[alloc][integrators]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  const Model model = build_model(whip::test::fitted_spec(25), ArmKind::planar);
  const int arm = model.summary.arm_dof;
  const Eigen::VectorXd phi_i = Eigen::VectorXd::Constant(arm, 0.1), phi_f = Eigen::VectorXd::Constant(arm, 0.5);
  // The movement starts within the counted steps; the controller is active from t = 0.
  auto controller = std::make_shared<ImpedanceController>(
      model, ImpedanceGains::planar(), ZeroTorqueTrajectory::discrete(phi_i, phi_f, 0.01, 0.8), 0.0);
  Inputs inputs;
  inputs.torque = [controller](double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) {
    (*controller)(t, q, qd, tau);
#ifdef WHIP_PLANT_ALLOCATION  // issue 23: a temporary in the step proves this test fails (docs in the commit)
    const Eigen::VectorXd planted = q + qd;
    tau[0] += 0.0 * planted[0];
#endif
  };
  for (IntegratorKind kind : {IntegratorKind::semi_implicit_euler, IntegratorKind::rk4, IntegratorKind::symplectic}) {
    IntegratorOptions options;
    options.kind = kind;
    options.dt = 1e-4;
    const long before_make = g_allocations.load();
    std::unique_ptr<Integrator> integrator = make_integrator(model, inputs, options);
    REQUIRE(g_allocations.load() > before_make);  // the counter sees the library's allocations
    auto* fixed = dynamic_cast<FixedStepIntegrator*>(integrator.get());
    REQUIRE(fixed != nullptr);
    Eigen::VectorXd q0 = Eigen::VectorXd::Constant(model.nv, 0.05), qd0 = Eigen::VectorXd::Constant(model.nv, 0.1);
    q0.head(arm) = phi_i;
    fixed->reset(0.0, q0, qd0);
    bool all_ok = true;
    for (int k = 0; k < 20; ++k) all_ok = fixed->step().ok() && all_ok;  // warm-up
    const long before = g_allocations.load();  // no Catch2 assertion inside: it allocates
    for (int k = 0; k < 300; ++k) all_ok = fixed->step().ok() && all_ok;
    const long by_step = g_allocations.load() - before;
    const long before_advance = g_allocations.load();
    all_ok = fixed->advance_to(fixed->time() + 300 * options.dt).ok() && all_ok;
    const long by_advance = g_allocations.load() - before_advance;
    CAPTURE(to_string(kind), fixed->step_index(), fixed->stats().factorizations);
    REQUIRE(all_ok);
    REQUIRE(fixed->step_index() == 620);
    REQUIRE(by_step == 0);
    REQUIRE(by_advance == 0);
  }
}

// The direction node (nq != nv): the passes, its configuration update and
// semi-implicit Euler and RK4 on the rotations, on the fitted whip held by the
// spatial arm.
TEST_CASE("direction-node dynamics and integrators allocate nothing per step", "[alloc][direction]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  WhipSpec w = WhipSpec::uniform(25, 0.072, 0.012, 0.242, 0.092);
  w.spatial = true;
  w.node_radius = default_spatial_node_radius;
  w.node_joint = NodeJoint::direction;
  const Model model = build_model(w, ArmKind::spatial);
  REQUIRE(model.nq == model.nv + 50);
  Data data(model);
  Eigen::VectorXd q = neutral_configuration(model), qd = Eigen::VectorXd::Constant(model.nv, 0.1);
  integrate_configuration(model, q, Eigen::VectorXd::Constant(model.nv, 0.3), 1.0);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(model.nq);
  bool all_ok = true;
  const long before = g_allocations.load();  // no Catch2 assertion inside: it allocates
  for (int k = 0; k < 10; ++k) {
    all_ok = all_ok && aba(model, data, q, qd, tau) == Status::ok;
    rnea(model, data, q, qd, data.qdd);
    crba(model, data, q);
    (void)energy(model, data, q, qd);
    configuration_rate(model, q, qd, rate);
    integrate_configuration(model, q, qd, 1e-4);
  }
  const long by_passes = g_allocations.load() - before;
  REQUIRE(all_ok);
  REQUIRE(by_passes == 0);
  for (IntegratorKind kind : {IntegratorKind::semi_implicit_euler, IntegratorKind::rk4}) {
    IntegratorOptions options;
    options.kind = kind;
    options.dt = 1e-4;
    std::unique_ptr<Integrator> integrator = make_integrator(model, Inputs{}, options);
    auto* fixed = dynamic_cast<FixedStepIntegrator*>(integrator.get());
    REQUIRE(fixed != nullptr);
    fixed->reset(0.0, q, qd);
    for (int k = 0; k < 20; ++k) all_ok = fixed->step().ok() && all_ok;  // warm-up
    const long before_steps = g_allocations.load();
    for (int k = 0; k < 300; ++k) all_ok = fixed->step().ok() && all_ok;
    all_ok = fixed->advance_to(fixed->time() + 300 * options.dt).ok() && all_ok;
    const long by_steps = g_allocations.load() - before_steps;
    CAPTURE(to_string(kind));
    REQUIRE(all_ok);
    REQUIRE(by_steps == 0);
  }
}

// The counter can fail: an Eigen temporary, allocated through malloc and never
// through operator new, is seen (the old operator-new hook counted it as 0).
TEST_CASE("the allocation counter sees an Eigen temporary", "[alloc]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  Eigen::VectorXd a = Eigen::VectorXd::Constant(64, 1.0);
  double sink = 0.0;
  const long n = allocations_of([&] {
    const Eigen::VectorXd temporary = a * 2.0;  // the planted allocation
    sink += temporary.sum();
  });
  CAPTURE(sink);
  REQUIRE(n >= 1);
}

// The whip task's step loop: an evaluation over 1 s and one over 0.5 s make the
// same allocations (the set-up's), so the 5,000 extra steps make none.
// The whip task's evaluation of the box's centre for 0.5 s and for 1 s: the
// longer run allocates no more than the shorter (nothing per step).
namespace {
void require_task_loop_allocates_nothing(const Model& arm_model, TaskKind kind, ImpedanceGains gains) {
  TaskOptions options;
  options.gains = std::move(gains);
  options.target = default_target(arm_model, kind, 1);
  options.duration = 0.5;
  const WhipTask half(arm_model, kind, options);
  options.duration = 1.0;
  const WhipTask full(arm_model, kind, options);
  Eigen::VectorXd lower, upper;
  task_bounds(kind, lower, upper);
  const Eigen::VectorXd x = 0.5 * (lower + upper);
  TaskEvaluation a, b;
  const long by_half = allocations_of([&] { a = half.evaluate(x); });
  const long by_full = allocations_of([&] { b = full.evaluate(x); });
  CAPTURE(by_half, by_full, a.message, b.message, a.steps, b.steps);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  REQUIRE(b.steps > a.steps);
  REQUIRE(by_full == by_half);
}
}  // namespace

TEST_CASE("the whip-task evaluation loop allocates nothing per step", "[alloc][task]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  require_task_loop_allocates_nothing(build_model(preset("fitted").whip, ArmKind::planar), TaskKind::planar,
                                      ImpedanceGains::planar());
}

TEST_CASE("the ball shoulder's task loop allocates nothing per step", "[alloc][task][ball]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  WhipSpec w = preset("fitted").whip;
  w.spatial = true;
  w.node_radius = default_spatial_node_radius;
  ArmSpec arm;
  arm.shoulder = Shoulder::ball;
  require_task_loop_allocates_nothing(build_model(w, ArmKind::spatial, arm), TaskKind::spatial,
                                      ImpedanceGains::spatial());
}

// Issue 39: the contact step (detection, rows, Newton) on the authors' N10
// file folded into 32 contacts, through System::acceleration.
TEST_CASE("the contact step allocates nothing", "[alloc][contact]") {
  if (!WHIP_COUNT_ALLOCATIONS) {
    WARN("allocation counting is off under AddressSanitizer: run the plain build's whip_tests");
    return;
  }
  const std::string path = std::string(WHIP_TEST_DATA_DIR) + "/1_2D_model_w_N10.xml";
  const MjcfImport imp = load_mjcf_file(path);
  const Model model = imp.config.build();
  Inputs inputs;
  inputs.contacts = std::make_shared<const ContactModel>(load_mjcf_contacts(path, imp, model).contacts);
  System system(model, inputs);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nv, 0.9), qd = Eigen::VectorXd::Constant(model.nv, 0.3);
  Eigen::VectorXd armature = 1e-4 * model.damping;
  q.head(2).setZero();
  system.acceleration(0.0, q, qd, &armature);  // warm-up
  bool all_ok = true;
  const long allocations = allocations_of([&] {
    for (int k = 0; k < 10; ++k) all_ok = all_ok && system.acceleration(0.0, q, qd, &armature) == Status::ok;
  });
  REQUIRE(all_ok);
  REQUIRE(system.contacts()->active() > 20);
  REQUIRE(allocations == 0);
}
