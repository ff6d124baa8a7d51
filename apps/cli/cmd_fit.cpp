// `whip fit`: identify a uniform whip's k and b from its lowest mode's
// frequency and decay time (thesis ch. 6, table 6.1; apps/studies/identification.hpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/studies/identification.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::cli {
namespace {

struct FitOptions {
  std::string frequency, decay_time, total_length, total_mass, nodes, sweep;
  bool json = false;
  bool quiet = false;
};

nlohmann::json result_json(int nodes, const ModalFitResult& r) {
  nlohmann::json j = to_json(r);
  j["nodes"] = nodes;
  return j;
}

std::vector<int> node_counts(const FitOptions& o) {
  if (o.sweep.empty()) {
    if (o.nodes.empty()) throw InputError("--nodes N (or --node-counts LIST) is required");
    return {checked_node_count(o.nodes, "--nodes")};
  }
  if (!o.nodes.empty()) throw InputError("--nodes with --node-counts: expected one of them, not both");
  return parse_node_counts(o.sweep, "--node-counts", 2000);
}

void print_text(const std::vector<studies::Identification>& results, bool sweep) {
  if (sweep) {
    fmt::print("{:>5}  {:>12}  {:>12}  {:>14}  {:>14}\n", "N", "k [N m/rad]", "b [N m s/rad]", "frequency [Hz]",
               "decay time [s]");
    for (const studies::Identification& i : results) {
      const ModalFitResult& r = i.fit;
      if (r.converged)
        fmt::print("{:>5}  {:>12.6g}  {:>12.6g}  {:>14.8g}  {:>14.8g}\n", i.nodes, r.stiffness, r.damping,
                   r.frequency_hz, r.decay_time_s);
      else
        fmt::print("{:>5}  no solution: {}\n", i.nodes, r.message);
    }
    return;
  }
  const ModalFitResult& r = results[0].fit;
  if (!r.converged) return;
  fmt::print("stiffness    {:.6g} N m/rad\n", r.stiffness);
  fmt::print("damping      {:.6g} N m s/rad\n", r.damping);
  fmt::print("frequency    {:.8g} Hz (lowest mode of the fitted whip)\n", r.frequency_hz);
  fmt::print("decay time   {:.8g} s\n", r.decay_time_s);
  fmt::print("start        k0 = {:.6g}, b0 = {:.6g} ({} residual evaluations)\n", r.start_stiffness,
             r.start_damping, r.evaluations);
}

void run_fit(const FitOptions& o) {
  studies::IdentificationOptions s;
  const auto need = [](const std::string& v, const char* name) {
    if (v.empty()) throw InputError(std::string(name) + " is required");
    return parse_number(v, name);
  };
  s.target.frequency_hz = need(o.frequency, "--frequency");
  s.target.decay_time_s = need(o.decay_time, "--decay-time");
  s.target.total_length = need(o.total_length, "--total-length");
  s.target.total_mass = need(o.total_mass, "--total-mass");
  s.node_counts = node_counts(o);
  const FlagNames flags = {{"frequency", "--frequency"}, {"decay time", "--decay-time"}, {"nodes", "--nodes"},
                           {"total length", "--total-length"}, {"total mass", "--total-mass"}};
  const std::vector<studies::Identification> results = with_flags(flags, [&] { return studies::run_identification(s); });
  const bool sweep = !o.sweep.empty();
  if (o.json && sweep) {
    nlohmann::json arr = nlohmann::json::array();
    for (const studies::Identification& i : results) arr.push_back(result_json(i.nodes, i.fit));
    print_json(nlohmann::json{{"sweep", arr}});
  } else if (o.json) {
    print_json(result_json(results[0].nodes, results[0].fit));
  } else {
    print_text(results, sweep);
  }
  for (const studies::Identification& i : results)
    if (!i.fit.converged) throw NumericalError(fmt::format("fit for N = {}: {}", i.nodes, i.fit.message));
}

}  // namespace

void register_fit(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      "fit", "Identify a uniform whip's stiffness k and damping b from its lowest mode (thesis ch. 6, table 6.1)");
  sub->add_option("--frequency", o->frequency, "Measured frequency F of the lowest mode [Hz]")->type_name("F");
  sub->add_option("--decay-time", o->decay_time, "Measured decay time tau of the lowest mode [s]")->type_name("TAU");
  sub->add_option("--nodes", o->nodes, "Number of whip nodes N (m = M/N, l = L/N)")->type_name("N");
  sub->add_option("--total-length", o->total_length, "Whip length L [m]")->type_name("L");
  sub->add_option("--total-mass", o->total_mass, "Whip mass M [kg]")->type_name("M");
  sub->add_option("--node-counts", o->sweep, "Fit every N in LIST (items N or A:B, e.g. 1:50) instead of one --nodes")
      ->type_name("LIST");
  sub->add_option("--sweep-nodes", o->sweep)->group("");  // deprecated spelling of --node-counts, hidden
  add_json_flag(*sub, o->json, "{stiffness, damping, frequency_hz, decay_time_s, converged, ...} ({sweep: [...]} with --node-counts)");
  add_quiet_flag(*sub, o->quiet);
  sub->footer("Exit 3 when no positive (k, b) exists (F not above the k = 0 frequency) or the fit does not converge.");
  sub->callback([o] { run_fit(*o); });
}

}  // namespace whip::cli
