// The step path allocates nothing: count global operator new calls around the
// dynamics and the controller after warm-up.
#include <atomic>
#include <cstdlib>
#include <new>

#include <catch2/catch.hpp>

#include "control/impedance.hpp"
#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/rnea.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace whip;

TEST_CASE("dynamics and control allocate nothing per step", "[alloc]") {
  for (bool spatial : {false, true}) {
    WhipSpec w = WhipSpec::uniform(25, 0.072, 0.012, 0.242, 0.092);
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
