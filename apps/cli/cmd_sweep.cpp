// `whip sweep SPEC.json --out DIR`: the sweep runner (apps/studies/sweep_study.hpp;
// the spec: docs/sweeps.md). On threads by default; under mpirun or srun, with
// a whip built with MPI, over the ranks. --resume skips the points with a
// complete record; `whip sweep --merge DIR` writes the table again.
#include <cstdlib>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/flag_names.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/studies/sweep_study.hpp"
#if WHIP_WITH_MPI
#include "apps/mpi/mpi_engine.hpp"
#endif

namespace whip::cli {
namespace {

struct SweepCliOptions {
  std::string spec, merge;
  studies::SweepRunOptions run;
  bool quiet = false, json = false;
};

// The MPI engine when launched by mpirun or srun; refused without MPI built in.
std::unique_ptr<studies::SweepEngine> make_engine() {
#if WHIP_WITH_MPI
  if (auto mpi = mpi::launched_engine()) return mpi;
#else
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v))
      throw InputError(fmt::format("launched by an MPI launcher ({} is set), but this whip was built without MPI: "
                                   "expected a build with -DWHIP_WITH_MPI=ON",
                                   v));
#endif
  return std::make_unique<studies::ThreadEngine>();
}

void print(const studies::SweepSummary& s, const studies::SweepSpec& spec, const std::string& dir, bool json) {
  if (json) {
    nlohmann::json j = s.to_json(spec.parameters);
    j["out"] = dir;
    print_json(j);
    return;
  }
  fmt::print("{} points ({} skipped, with records before this run): {} ok, {} failed; {:.1f} s of point time\n",
             s.points, s.skipped, s.ok, s.failed, s.point_seconds);
  if (s.remaining > 0) {
    fmt::print("{} points have no record yet (--limit): run the same command with --resume to go on; the table is "
               "written when every point has one\n",
               s.remaining);
    if (s.argmin >= 0)
      fmt::print("so far: L* min {:.6f} m at point {}, mean {:.6f} m, max {:.6f} m\n", s.L_min, s.argmin, s.L_mean,
                 s.L_max);
    return;
  }
  if (s.argmin >= 0)
    fmt::print("L* min {:.6f} m at point {}, mean {:.6f} m, max {:.6f} m; table {}/table.csv\n", s.L_min, s.argmin,
               s.L_mean, s.L_max, dir);
}

int exit_code_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return exit_bad_input;
  if (dynamic_cast<const NumericalError*>(&e)) return exit_numerical;
  if (dynamic_cast<const IoError*>(&e)) return exit_io;
  return exit_internal;
}

const FlagNames& sweep_flags() {
  static const FlagNames f = {{"output folder", "--out"}, {"threads", "--threads"}, {"limit", "--limit"}};
  return f;
}

void run_sweep_command(SweepCliOptions o) {
  if (!o.merge.empty()) {
    if (!o.spec.empty() || !o.run.out_dir.empty()) throw InputError("--merge DIR: expected no SPEC and no --out");
    const auto s = studies::merge_sweep(o.merge);
    print(s, studies::load_sweep_spec(o.merge + "/spec.json"), o.merge, o.json);
    return;
  }
  if (o.spec.empty()) throw InputError("SPEC missing: expected whip sweep SPEC.json --out DIR (or --merge DIR)");
  const studies::SweepSpec spec = studies::load_sweep_spec(o.spec);
  auto engine = make_engine();
  std::unique_ptr<ProgressLine> progress;
  if (engine->rank() == 0 && !o.quiet)
    o.run.progress = [&](long done, long total) {
      if (!progress) progress = std::make_unique<ProgressLine>("sweep: point", total, true);
      progress->update(done);
    };
  studies::SweepSummary s;
  try {
    s = with_flags(sweep_flags(), [&] { return studies::run_sweep(spec, o.run, *engine); });
  } catch (const std::exception& e) {
    if (engine->ranks() > 1)  // one rank failed alone: stop them all, with its one line and exit code
      engine->abort(fmt::format("whip: error: rank {}: {}", engine->rank(), e.what()), exit_code_of(e));
    throw;
  }
  if (progress) progress->finish();
  if (engine->rank() == 0) print(s, spec, o.run.out_dir, o.json);
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepCliOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Run a sweep spec: every point an evaluation or an optimisation (docs/sweeps.md)");
  sub->add_option("spec", o->spec, "The sweep spec (JSON; examples in data/sweeps/)")->type_name("SPEC.json");
  sub->add_option("--out", o->run.out_dir, "Folder of the records, the table and the summary")->type_name("DIR");
  sub->add_option("--threads", o->run.threads, "Worker threads per process " + default_note(o->run.threads) + "; 0: all cores");
  sub->add_flag("--resume", o->run.resume, "Skip the points with a complete record in DIR");
  sub->add_option("--limit", o->run.limit,
                  "Run at most N of the points without a record, the first in point order (a trial, or one chunk "
                  "that --resume continues; default 0: all); the table is written once every point has a record")
      ->type_name("N");
  sub->add_option("--merge", o->merge, "Only merge DIR's records into its table")->type_name("DIR");
  add_json_flag(*sub, o->json, "{points, done, failed, best, ...} (the summary)");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_sweep_command(*o); });
}

}  // namespace whip::cli
