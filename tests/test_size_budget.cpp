// The size budget (core/size_budget.hpp, issue 23): each refused quantity
// throws InputError naming the quantity and the limit, before anything runs.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "integrators/integrator.hpp"

using namespace whip;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
}  // namespace

TEST_CASE("node counts: one limit and one overflow check", "[budget]") {
  REQUIRE(checked_node_count("3", "--nodes") == 3);
  REQUIRE(checked_node_count(" +100000 ", "--nodes") == max_whip_nodes);
  REQUIRE_THAT(message_of([] { checked_node_count("4294967299", "--nodes"); }),
               Catch::Contains("--nodes 4294967299: expected an integer 1 <= N <= 100000"));
  REQUIRE_THAT(message_of([] { checked_node_count("99999999999999999999999", "whip.nodes ="); }),
               Catch::Contains("99999999999999999999999") && Catch::Contains("100000"));
  REQUIRE_THAT(message_of([] { checked_node_count("0", "--nodes"); }), Catch::Contains("--nodes 0"));
  REQUIRE_THAT(message_of([] { checked_node_count("-3", "--nodes"); }), Catch::Contains("--nodes -3"));
  REQUIRE_THAT(message_of([] { checked_node_count("3.5", "--nodes"); }), Catch::Contains("is not an integer"));
}

TEST_CASE("steps and samples are counted with overflow checks", "[budget]") {
  REQUIRE(checked_step_count(1.0, 1e-4) == 10000);
  REQUIRE(checked_step_count(0.0, 1e-4) == 0);
  REQUIRE_THAT(message_of([] { checked_step_count(1.0, 1e-300); }),
               Catch::Contains("steps (duration / dt)") && Catch::Contains("at most 1000000000"));
  REQUIRE_THAT(message_of([] { checked_step_count(1e308, 1e-4); }), Catch::Contains("1e+308"));
  REQUIRE_THAT(message_of([] { checked_step_count(0.1, 1.0); }), Catch::Contains("expected dt <= duration"));
  REQUIRE_THAT(message_of([] { checked_intervals(1.0, 1e-308, "samples", max_samples); }),
               Catch::Contains("samples") && Catch::Contains("100000000"));
  REQUIRE_THAT(message_of([] { checked_intervals(std::numeric_limits<double>::infinity(), 1.0, "samples", 10); }),
               Catch::Contains("inf"));
}

TEST_CASE("products and memory are checked against the budget", "[budget]") {
  REQUIRE(checked_product(3, 4, "points") == 12);
  REQUIRE_THAT(message_of([] { checked_product(std::int64_t{1} << 40, std::int64_t{1} << 40, "grid points"); }),
               Catch::Contains("grid points") && Catch::Contains("overflows"));
  REQUIRE(memory_budget_bytes() > (std::int64_t{1} << 28));
  check_memory(1000, 1000, 8, "a small matrix");
  REQUIRE_THAT(message_of([] { check_memory(1000000, 1000000, 8, "the mass matrix (CRBA)"); }),
               Catch::Contains("the mass matrix (CRBA) needs 8e+03 GB") && Catch::Contains("memory budget"));
}
