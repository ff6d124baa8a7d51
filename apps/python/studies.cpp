// The studies (apps/studies) as Python calls, the GIL released while they run:
// chapter 4's energy study (figures 4-4, 4-5) and the work-precision study.
// identification.cpp holds chapters 5 and 6.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "apps/studies/energy_study.hpp"
#include "apps/studies/work_precision_study.hpp"

namespace whip::python {
namespace {

py::object run_dict(const studies::EnergyRun& r) {
  py::dict d;
  d["nodes"] = r.nodes;
  d["ok"] = r.ok;
  d["message"] = r.message;
  d["E0"] = r.E0;
  d["E_end"] = r.E_end;
  d["E_rest"] = r.E_rest;
  d["drift_rel"] = r.drift_rel;
  d["drift_rel_dynamic"] = r.drift_rel_dynamic;
  d["max_dev_rel"] = r.max_dev_rel;
  d["trend_rel"] = r.trend_rel;
  d["trend_stderr_rel"] = r.trend_stderr_rel;
  d["steps"] = r.steps;
  d["evaluations"] = r.evaluations;
  d["wall_s"] = r.wall_s;
  return make_result("EnergyRun", d);
}

py::list energy_study(const std::string& method, const std::vector<int>& node_counts,
                      std::optional<double> duration, std::optional<double> angle, const std::string& integrator,
                      double dt, double rtol, double atol, const std::string& series_dir) {
  studies::EnergyStudyOptions o;
  o.method = studies::parse_energy_method(method);
  o.node_counts = node_counts;
  o.duration = duration;
  o.angle = angle;
  o.integrator = integrator_options(integrator, dt, rtol, atol);
  o.series_dir = series_dir;
  studies::EnergyStudyResult r;
  {
    py::gil_scoped_release release;
    r = studies::run_energy_study(o);
  }
  py::list runs;
  for (const studies::EnergyRun& run : r.runs) runs.append(run_dict(run));
  return runs;
}

py::object work_precision_run(const WorkPrecisionRun& r) {
  py::dict d;
  d["label"] = r.config.label;
  d["dt"] = r.config.options.dt;
  d["rtol"] = r.config.options.rtol;
  d["ok"] = r.ok;
  d["message"] = r.message;
  d["steps"] = r.stats.steps;
  d["evaluations"] = r.stats.evaluations;
  d["wall_s"] = r.wall_s;
  d["max_energy_error_rel"] = r.max_energy_error_rel;
  d["tip"] = Eigen::VectorXd(r.tip);
  d["tip_error"] = r.tip_error;
  return make_result("WorkPrecisionRun", d);
}

py::object work_precision_study(int nodes, double duration, const std::vector<std::string>& labels,
                              const std::vector<double>& dts, const std::vector<double>& rtols, double reference_dt,
                              double target, int repeats) {
  studies::WorkPrecisionStudyOptions o;
  o.c.nodes = nodes;
  o.c.duration = duration;
  if (!labels.empty()) o.labels = labels;
  o.dts = dts;
  if (!rtols.empty()) o.rtols = rtols;
  o.reference_dt = reference_dt;
  o.target = target;
  o.repeats = repeats;
  studies::WorkPrecisionStudyResult r;
  {
    py::gil_scoped_release release;
    r = studies::run_work_precision_study(o);
  }
  py::list runs;
  for (const WorkPrecisionRun& run : r.runs) runs.append(work_precision_run(run));
  py::dict d;
  d["runs"] = runs;
  d["reference"] = work_precision_run(r.reference);
  d["discrepancy"] = r.discrepancy;  // |reference tip - its CVODE Adams cross-check| [m]
  d["cheapest"] = r.cheapest;        // per label: index into runs reaching the target, or -1
  d["best"] = r.best;
  d["baseline"] = r.baseline;
  return make_result("WorkPrecisionStudy", d);
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("energy_study", &energy_study, py::arg("method") = "release", py::arg("node_counts") = std::vector<int>{1, 5},
        py::kw_only(), py::arg("duration") = py::none(), py::arg("angle") = py::none(),
        py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4, py::arg("rtol") = 1e-8,
        py::arg("atol") = 1e-10, py::arg("series_dir") = "",
        "Chapter 4's energy study (as `whip energy`): a lossless chain on a fixed pivot per N, released from an "
        "angle ('release', figure 4-4: (l, m, k, b) = (0.1, 0.1, 0, 0), 0.3 rad, 60 s) or excited by eq. 4.1 "
        "('excite', figure 4-5, 300 s). One dict per N: E0, E_end, drift_rel, max_dev_rel, trend_rel, ...; "
        "series_dir: DIR/energy_<method>_N<N>.csv per run (plot with share/whip/plots/plot_energy.py).");
  m.def("work_precision_study", &work_precision_study, py::kw_only(), py::arg("nodes") = 10,
        py::arg("duration") = 3.0, py::arg("labels") = std::vector<std::string>{},
        py::arg("dts") = std::vector<double>{}, py::arg("rtols") = std::vector<double>{},
        py::arg("reference_dt") = 1e-5, py::arg("target") = 1e-6, py::arg("repeats") = 3,
        "The work-precision study (as `whip integrators`): chapter 4's release case (N nodes, T s) by each scheme "
        "(labels: semi-implicit-euler, symplectic, rk4, cvode-bdf, cvode-adams; default all) at the steps dts "
        "(default per scheme) or CVODE tolerances rtols, each run's tip error at T against RK4 at reference_dt. "
        "Returns runs, reference, discrepancy, cheapest (per label, reaching target [m]), best, baseline.");
}

}  // namespace whip::python
