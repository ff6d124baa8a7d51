#include "apps/studies/engine_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"

namespace whip {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

IntegratorRun::IntegratorRun(const Model& model, Inputs inputs, const IntegratorOptions& options, Eigen::VectorXd q0)
    : integrator_(make_integrator(model, std::move(inputs), options)),
      loop_(*integrator_, options.divergence),
      q0_(std::move(q0)),
      h_(options.dt) {
  if (!integrator_->fixed_step()) throw InputError("timing needs a fixed-step integrator: expected not cvode");
  restart();
}

void IntegratorRun::restart() {
  if (!loop_.start(0.0, q0_, Eigen::VectorXd::Zero(integrator_->model().nv))) loop_.failure().raise();
  k_ = 0;
}

void IntegratorRun::run(long steps) {
  for (long i = 0; i < steps; ++i)
    if (!loop_.advance_to(static_cast<double>(++k_) * h_)) loop_.failure().raise();
}

std::vector<double> time_alternately(const std::vector<Stepper*>& steppers, int rounds, long steps, long horizon) {
  if (rounds < 1) throw InputError(fmt::format("timing rounds = {}: expected >= 1", rounds));
  if (steps < 1) throw InputError(fmt::format("timing steps = {}: expected >= 1", steps));
  if (horizon < steps) throw InputError(fmt::format("timing horizon {} steps: expected >= the {} steps of a round", horizon, steps));
  std::vector<long> done(steppers.size(), 0);
  for (Stepper* s : steppers) {  // warm-up: caches, branch predictors, lazy allocations
    s->restart();
    s->run(steps);
    s->restart();
  }
  std::vector<std::vector<double>> us(steppers.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t i = 0; i < steppers.size(); ++i) {
      if (done[i] + steps > horizon) {
        steppers[i]->restart();
        done[i] = 0;
      }
      const auto start = std::chrono::steady_clock::now();
      steppers[i]->run(steps);
      us[i].push_back(1e6 * seconds_since(start) / static_cast<double>(steps));
      done[i] += steps;
    }
  std::vector<double> out;
  for (auto& v : us) out.push_back(median(v));
  return out;
}

std::vector<double> time_evaluations(const std::vector<const WhipTask*>& tasks, const Eigen::VectorXd& params,
                                     int rounds) {
  if (rounds < 1) throw InputError(fmt::format("rounds {}: expected >= 1", rounds));
  std::vector<std::vector<double>> wall(tasks.size());
  for (int r = 0; r <= rounds; ++r)  // round 0 warms up
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      const TaskEvaluation e = tasks[i]->evaluate(params);
      if (!e.ok) throw NumericalError(fmt::format("the timed evaluation failed: {}", e.message), e.failure_time);
      if (r > 0) wall[i].push_back(seconds_since(start));
    }
  std::vector<double> out;
  for (auto& v : wall) out.push_back(median(v));
  return out;
}

double aba_ns_per_dof(const Model& model, int repeats, long calls) {
  if (repeats < 1 || calls < 1) throw InputError(fmt::format("repeats {} and calls {}: expected >= 1", repeats, calls));
  Data data(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::VectorXd dq(model.nv), qd(model.nv), tau(model.nv);
  for (int i = 0; i < model.nv; ++i) {
    dq[i] = u(rng);
    qd[i] = u(rng);
    tau[i] = 0.1 * u(rng);
  }
  Eigen::VectorXd q = neutral_configuration(model);  // the random angles (or turns of a direction) from rest
  integrate_configuration(model, q, dq, 1.0);
  std::vector<double> ns;
  double sink = 0.0;
  for (int r = 0; r <= repeats; ++r) {  // round 0 warms up
    const auto start = std::chrono::steady_clock::now();
    for (long c = 0; c < calls; ++c) {
      aba(model, data, q, qd, tau);
      sink += data.qdd[0];
    }
    if (r > 0) ns.push_back(1e9 * seconds_since(start) / static_cast<double>(calls * model.nv));
  }
  if (!std::isfinite(sink)) throw std::runtime_error("ABA produced a non-finite result while timing");
  return median(ns);
}

}  // namespace whip
