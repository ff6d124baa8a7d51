// Issue 39, item 4: the cost of a step with contacts on, as a ratio measured
// in one process (hidden: run `whip_tests "[.contact-cost]"`; wall time on a
// shared machine is noisy, so each figure is the best of several rounds).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "core/io/mjcf_contacts.hpp"
#include "core/io/mjcf_import.hpp"
#include "integrators/system.hpp"

using namespace whip;

namespace {

// Best-of-rounds seconds per System::acceleration call at (q, qd).
double seconds_per_call(System& s, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& arm) {
  double best = 1e9;
  for (int round = 0; round < 7; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 2000; ++k) s.acceleration(0.0, q, qd, &arm);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 2000;
    best = std::min(best, dt);
  }
  return best;
}

}  // namespace

TEST_CASE("contact step cost: none active and up to five active, against the contact-free step", "[.contact-cost]") {
  for (const char* name : {"1_2D_model_w_N10.xml", "1_2D_model_w_N25.xml"}) {
    const std::string path = std::string(WHIP_TEST_DATA_DIR) + "/" + name;
    const MjcfImport imp = load_mjcf_file(path);
    const Model model = imp.config.build();
    Inputs with;
    with.contacts = std::make_shared<const ContactModel>(load_mjcf_contacts(path, imp, model).contacts);
    System off(model, Inputs{}), on(model, with);
    const Eigen::VectorXd arm = 1e-4 * model.damping, qd = Eigen::VectorXd::Constant(model.nv, 0.1);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv);
    on.acceleration(0.0, q, qd, &arm);
    REQUIRE(on.contacts()->active() == 0);
    const double base = seconds_per_call(off, q, qd, arm), none = seconds_per_call(on, q, qd, arm);
    // A curl of the whip with one to five contacts.
    int active = 0;
    for (double curl = 0.05; curl < 1.5 && !(active >= 1 && active <= 5); curl += 0.01) {
      q.tail(model.nv - 2).setConstant(curl);
      on.acceleration(0.0, q, qd, &arm);
      active = on.contacts()->active();
    }
    REQUIRE(active >= 1);
    REQUIRE(active <= 5);
    const double base2 = seconds_per_call(off, q, qd, arm), some = seconds_per_call(on, q, qd, arm);
    std::printf("%s: contact-free %.3g us; contacts on, none active %.3g us (x%.2f); %d active %.3g us (x%.2f)\n",
                name, 1e6 * base, 1e6 * none, none / base, active, 1e6 * some, some / base2);
  }
}
