// The one point runner (apps/studies/point_runner.hpp) under the sweep, the
// landscape and the optimiser comparison: every index runs exactly once on any
// thread count, in memory or into shard files that the sweep's reader reads
// back, and a point's error reaches the caller.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <string>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "apps/studies/point_runner.hpp"
#include "apps/studies/sweep_records.hpp"
#include "core/error.hpp"

using namespace whip;
using nlohmann::json;

namespace {

studies::PointRunOptions options(long n, int threads) {
  studies::PointRunOptions o;
  for (long i = n - 1; i >= 0; --i) o.todo.push_back(i);  // handed out in this (descending) order
  o.threads = threads;
  return o;
}

json square(long i) { return json{{"index", i}, {"value", static_cast<double>(i * i)}}; }

class TwoRanks : public studies::ThreadEngine {
 public:
  int ranks() const override { return 2; }
};

}  // namespace

TEST_CASE("point runner: in memory, every index exactly once on 1, 2 and 3 threads", "[point_runner]") {
  for (int threads : {1, 2, 3}) {
    studies::ThreadEngine engine;
    std::multiset<long> seen;
    long handed = 0;
    studies::PointRunOptions o = options(50, threads);
    o.progress = [&](long k, long total) {
      handed = std::max(handed, k);
      REQUIRE(total == 50);
    };
    studies::run_points(o, engine, square, [&](long index, const json& rec) {
      REQUIRE(rec["index"].get<long>() == index);
      REQUIRE(rec["value"].get<double>() == static_cast<double>(index * index));
      seen.insert(index);
    });
    REQUIRE(seen.size() == 50);
    for (long i = 0; i < 50; ++i) REQUIRE(seen.count(i) == 1);
    REQUIRE(handed == 50);
  }
}

TEST_CASE("point runner: shard files hold one complete record per point", "[point_runner]") {
  const auto dir = std::filesystem::temp_directory_path() / ("whip_test_point_runner_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  studies::write_sweep_spec(dir.string(), json{{"test", 1}}.dump());
  studies::ThreadEngine engine;
  studies::PointRunOptions o = options(40, 3);
  o.shard_dir = dir.string();
  o.attempt = 2;
  long sunk = 0;
  studies::run_points(o, engine, square, [&](long, const json&) { ++sunk; });
  REQUIRE(sunk == 40);
  const studies::SweepRecords r = studies::read_sweep_records(dir.string(), 40);
  REQUIRE(r.by_index.size() == 40);
  REQUIRE(r.torn == 0);
  REQUIRE(r.duplicates == 0);
  REQUIRE(r.last_attempt == 2);
  REQUIRE(r.by_index.at(7)["value"].get<double>() == 49.0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("point runner: a point's error reaches the caller; memory needs one process", "[point_runner]") {
  studies::ThreadEngine engine;
  const studies::PointFunction failing = [](long i) -> json {
    if (i == 13) throw InputError("point 13 is bad");
    return square(i);
  };
  REQUIRE_THROWS_WITH(studies::run_points(options(30, 2), engine, failing), "point 13 is bad");
  TwoRanks two;
  REQUIRE_THROWS_WITH(studies::run_points(options(3, 1), two, square, [](long, const json&) {}),
                      Catch::Contains("expected a records folder"));
}
