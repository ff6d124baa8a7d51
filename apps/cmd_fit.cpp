// `whip fit`: identify a uniform whip's k and b from its lowest mode's
// frequency and decay time (thesis ch. 6, table 6.1).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/list_parse.hpp"
#include "core/error.hpp"
#include "dynamics/linearization.hpp"
#include "dynamics/modal_fit.hpp"

namespace whip::cli {
namespace {

struct FitOptions {
  std::string frequency, decay_time, total_length, total_mass, nodes, sweep;
  bool json = false;
};

nlohmann::json result_json(int nodes, const ModalFitResult& r) {
  nlohmann::json j = {{"nodes", nodes},
                      {"converged", r.converged},
                      {"feasible", r.feasible},
                      {"zero_stiffness_frequency_hz", r.zero_stiffness_frequency_hz}};
  if (r.converged) {
    j["stiffness"] = r.stiffness;
    j["damping"] = r.damping;
    j["frequency_hz"] = r.frequency_hz;
    j["decay_time_s"] = r.decay_time_s;
    j["start"] = {{"stiffness", r.start_stiffness}, {"damping", r.start_damping}};
    j["evaluations"] = r.evaluations;
  } else {
    // Never a negative or NaN parameter: no values when there is no solution.
    j["stiffness"] = nullptr;
    j["damping"] = nullptr;
    j["frequency_hz"] = nullptr;
    j["decay_time_s"] = nullptr;
    j["message"] = r.message;
  }
  return j;
}

void run_fit(const FitOptions& o) {
  ModalFitTarget t;
  const auto need = [](const std::string& v, const char* name) {
    if (v.empty()) throw InputError(std::string(name) + " is required");
    return parse_number(v, name);
  };
  t.frequency_hz = need(o.frequency, "--frequency");
  t.decay_time_s = need(o.decay_time, "--decay-time");
  t.total_length = need(o.total_length, "--total-length");
  t.total_mass = need(o.total_mass, "--total-mass");

  std::vector<int> node_counts;
  if (!o.sweep.empty()) {
    if (!o.nodes.empty()) throw InputError("give either --nodes or --sweep-nodes, not both");
    const auto colon = o.sweep.find(':');
    if (colon == std::string::npos) throw InputError("--sweep-nodes '" + o.sweep + "' is not A:B (e.g. 1:50)");
    const int a = parse_integer(o.sweep.substr(0, colon), "--sweep-nodes start");
    const int b = parse_integer(o.sweep.substr(colon + 1), "--sweep-nodes end");
    if (a < 1 || b < a || b > 2000) throw InputError("--sweep-nodes '" + o.sweep + "': expected 1 <= A <= B <= 2000");
    for (int n = a; n <= b; ++n) node_counts.push_back(n);
  } else {
    if (o.nodes.empty()) throw InputError("--nodes (or --sweep-nodes A:B) is required");
    t.nodes = parse_integer(o.nodes, "--nodes");
    node_counts.push_back(t.nodes);
  }

  std::vector<ModalFitResult> results;
  bool all_ok = true;
  for (int n : node_counts) {
    ModalFitTarget tn = t;
    tn.nodes = n;
    try {
      results.push_back(fit_lowest_mode(tn));
    } catch (const LinearizationError& e) {
      throw NumericalError(e.what());
    }
    all_ok = all_ok && results.back().converged;
  }

  const bool sweep = !o.sweep.empty();
  if (o.json) {
    if (sweep) {
      nlohmann::json arr = nlohmann::json::array();
      for (std::size_t i = 0; i < results.size(); ++i) arr.push_back(result_json(node_counts[i], results[i]));
      fmt::print("{}\n", nlohmann::json{{"sweep", arr}}.dump());
    } else {
      fmt::print("{}\n", result_json(node_counts[0], results[0]).dump());
    }
  } else if (sweep) {
    fmt::print("{:>5}  {:>12}  {:>12}  {:>14}  {:>14}\n", "N", "k [N m/rad]", "b [N m s/rad]", "frequency [Hz]",
               "decay time [s]");
    for (std::size_t i = 0; i < results.size(); ++i) {
      const ModalFitResult& r = results[i];
      if (r.converged)
        fmt::print("{:>5}  {:>12.6g}  {:>12.6g}  {:>14.8g}  {:>14.8g}\n", node_counts[i], r.stiffness, r.damping,
                   r.frequency_hz, r.decay_time_s);
      else
        fmt::print("{:>5}  no solution: {}\n", node_counts[i], r.message);
    }
  } else if (results[0].converged) {
    const ModalFitResult& r = results[0];
    fmt::print("stiffness    {:.6g} N m/rad\n", r.stiffness);
    fmt::print("damping      {:.6g} N m s/rad\n", r.damping);
    fmt::print("frequency    {:.8g} Hz (lowest mode of the fitted whip)\n", r.frequency_hz);
    fmt::print("decay time   {:.8g} s\n", r.decay_time_s);
    fmt::print("start        k0 = {:.6g}, b0 = {:.6g} ({} residual evaluations)\n", r.start_stiffness,
               r.start_damping, r.evaluations);
  }
  if (!all_ok) {
    for (std::size_t i = 0; i < results.size(); ++i)
      if (!results[i].converged)
        throw NumericalError(fmt::format("fit for N = {}: {}", node_counts[i], results[i].message));
  }
}

}  // namespace

void register_fit(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      "fit", "Identify a uniform whip's stiffness k and damping b from its lowest mode (thesis ch. 6, table 6.1)");
  sub->add_option("--frequency", o->frequency, "Measured frequency F of the lowest mode [Hz]")->type_name("F");
  sub->add_option("--decay-time", o->decay_time, "Measured decay time tau of the lowest mode [s]")->type_name("TAU");
  sub->add_option("--nodes", o->nodes, "Number of nodes N (m = M/N, l = L/N)")->type_name("N");
  sub->add_option("--total-length", o->total_length, "Whip length L [m]")->type_name("L");
  sub->add_option("--total-mass", o->total_mass, "Whip mass M [kg]")->type_name("M");
  sub->add_option("--sweep-nodes", o->sweep, "Fit every N in A..B instead of one --nodes")->type_name("A:B");
  sub->add_flag("--json", o->json,
                "Print JSON {stiffness, damping, frequency_hz, decay_time_s, converged, ...} ({\"sweep\": [...]} with "
                "--sweep-nodes)");
  sub->footer("Exit 3 when no positive (k, b) exists (F not above the k = 0 frequency) or the fit does not converge.");
  sub->callback([o] { run_fit(*o); });
}

}  // namespace whip::cli
