// whip_step_ratio: the controlled step of the whip task (planar N25 fitted
// whip and spatial T1, at the thesis's optima) against the general 6-D
// baseline ABA (apps/bench/baseline.cpp) on the same model, in one process.
// The ratio baseline-ABA time / step time cancels the machine's speed, so it
// is a speed smoke check that does not depend on the machine (issue 35 item 3).
//
//   whip_step_ratio measure [ROUNDS]         JSON: step and baseline us, ratio, per model
//   whip_step_ratio check FILE [ROUNDS]      exit 1 when a ratio is more than FILE's
//                                            tolerance below FILE's recorded figure
//   whip_step_ratio profile planar|spatial STEPS   only the controlled steps (perf, callgrind)
//
// Robust to load: the two alternate in short rounds timed in this thread's CPU
// time, and the ratio is the median over the rounds (measure below).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <time.h>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/bench/baseline.hpp"
#include "apps/studies/engine_timing.hpp"
#include "apps/studies/task_study.hpp"
#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "optimize/thesis_data.hpp"

namespace {

using namespace whip;

// The baseline ABA at a fixed random state of the task's model.
class BaselineAba final : public Stepper {
 public:
  explicit BaselineAba(const Model& model) : model_(model), s_(model), q_(neutral_configuration(model)) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    Eigen::VectorXd dq(model.nv);
    qd_.resize(model.nv);
    tau_.resize(model.nv);
    for (int i = 0; i < model.nv; ++i) {
      dq[i] = u(rng);
      qd_[i] = u(rng);
      tau_[i] = 0.1 * u(rng);
    }
    integrate_configuration(model, q_, dq, 1.0);
  }
  void restart() override {}
  void run(long steps) override {
    for (long i = 0; i < steps; ++i) {
      baseline::aba(model_, s_, q_, qd_, tau_);
      sink_ += s_.qdd[0];
    }
    if (!std::isfinite(sink_)) throw NumericalError("the baseline ABA gave a non-finite result");
  }

 private:
  const Model& model_;
  baseline::Scratch s_;
  Eigen::VectorXd q_, qd_, tau_;
  double sink_ = 0.0;
};

struct Case {
  const char* name;
  TaskKind kind;
};
constexpr Case cases[] = {{"planar", TaskKind::planar}, {"spatial", TaskKind::spatial}};

studies::TaskSetup make_case(const Case& c) {
  const studies::TaskSetupOptions defaults;  // semi-implicit Euler at h = 1e-4, T = 3 s
  return studies::make_preset_task(defaults, c.kind, "fitted", 1);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// This thread's CPU time [s]: a round another process preempts is not charged
// for the time it waited (the machine may be loaded: the ratio must not care).
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class F>
double cpu_us(long calls, F&& f) {
  const double start = thread_seconds();
  f();
  return 1e6 * (thread_seconds() - start) / static_cast<double>(calls);
}

// `rounds` pairs of adjacent rounds, the step's 500 steps then 500 baseline ABA
// calls; each pair gives a ratio, and the median of the pairs is reported (a
// round that shared the cache with another process moves one pair, not the median).
nlohmann::json measure(int rounds) {
  nlohmann::json out;
  for (const Case& c : cases) {
    const studies::TaskSetup setup = make_case(c);
    const WhipTask& task = *setup.task;
    const TaskInputs in = task.inputs(thesis_optimum(c.name, "fitted", 1).params_vector());
    IntegratorRun step(task.model(), in.inputs, task.options().integrator, in.q0);
    BaselineAba base(task.model());
    const long steps = 500, horizon = std::lround(task.options().duration / task.options().integrator.dt);
    std::vector<double> ratios, step_us, base_us;
    step.run(steps);  // warm-up
    base.run(steps);
    long done = steps;
    for (int r = 0; r < rounds; ++r) {
      if (done + steps > horizon) {
        step.restart();
        done = 0;
      }
      step_us.push_back(cpu_us(steps, [&] { step.run(steps); }));
      done += steps;
      base_us.push_back(cpu_us(steps, [&] { base.run(steps); }));
      ratios.push_back(base_us.back() / step_us.back());
    }
    out[c.name] = {{"dof", task.model().nv}, {"step_us", median(step_us)}, {"baseline_aba_us", median(base_us)},
                   {"ratio", median(ratios)}, {"rounds", rounds}};
  }
  return out;
}

int check(const std::string& file, int rounds) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("cannot read the recorded ratios '{}'", file));
  const nlohmann::json recorded = nlohmann::json::parse(in);
  const double tolerance = recorded.at("tolerance").get<double>();
  const nlohmann::json now = measure(rounds);
  int failures = 0;
  for (const Case& c : cases) {
    const double want = recorded.at("ratio").at(c.name).get<double>();
    const double got = now[c.name]["ratio"].get<double>();
    const bool ok = got >= (1.0 - tolerance) * want;
    fmt::print("{}: step {:.3f} us, baseline ABA {:.3f} us, ratio {:.3f} (recorded {:.3f}, floor {:.3f}): {}\n",
               c.name, now[c.name]["step_us"].get<double>(), now[c.name]["baseline_aba_us"].get<double>(), got, want,
               (1.0 - tolerance) * want, ok ? "ok" : "SLOWER");
    if (!ok) ++failures;
  }
  return failures ? 1 : 0;
}

int profile(const std::string& name, long steps) {
  for (const Case& c : cases) {
    if (name != c.name) continue;
    const studies::TaskSetup setup = make_case(c);
    const WhipTask& task = *setup.task;
    const TaskInputs in = task.inputs(thesis_optimum(c.name, "fitted", 1).params_vector());
    IntegratorRun step(task.model(), in.inputs, task.options().integrator, in.q0);
    const long horizon = std::lround(task.options().duration / task.options().integrator.dt);
    for (long done = 0; done < steps; done += horizon) {
      step.restart();
      step.run(std::min(horizon, steps - done));
    }
    return 0;
  }
  throw InputError(fmt::format("model '{}': expected planar or spatial", name));
}

long positive(const char* text, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (!end || *end || v < 1) throw InputError(fmt::format("{} '{}': expected an integer >= 1", what, text));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "measure") {
      const int rounds = argc > 2 ? static_cast<int>(positive(argv[2], "rounds")) : 201;
      fmt::print("{}\n", measure(rounds).dump(2));
      return 0;
    }
    if (mode == "check" && argc > 2) return check(argv[2], argc > 3 ? static_cast<int>(positive(argv[3], "rounds")) : 201);
    if (mode == "profile" && argc > 3) return profile(argv[2], positive(argv[3], "steps"));
    std::fprintf(stderr, "usage: whip_step_ratio measure [ROUNDS] | check FILE [ROUNDS] | profile planar|spatial STEPS\n");
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "whip_step_ratio: %s\n", e.what());
    return 2;
  }
}
