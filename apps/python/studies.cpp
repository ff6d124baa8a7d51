// The studies (apps/studies) as Python calls, the GIL released while they run.
// Chapter 4's energy study (figures 4-4, 4-5) and chapter 6's k, b identification (table 6.1).
#include <optional>
#include <vector>

#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include <whip/studies/energy_study.hpp>
#include <whip/studies/identification.hpp>

namespace whip::python {
namespace {

py::dict run_dict(const studies::EnergyRun& r) {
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
  return d;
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

py::list identify(double frequency_hz, double decay_time_s, const std::vector<int>& node_counts,
                  double total_length, double total_mass) {
  studies::IdentificationOptions o;
  o.target.frequency_hz = frequency_hz;
  o.target.decay_time_s = decay_time_s;
  o.target.total_length = total_length;
  o.target.total_mass = total_mass;
  o.node_counts = node_counts;
  std::vector<studies::Identification> fits;
  {
    py::gil_scoped_release release;
    fits = studies::run_identification(o);
  }
  py::list out;
  for (const studies::Identification& f : fits) {
    py::dict d;
    d["nodes"] = f.nodes;
    d["stiffness"] = f.fit.stiffness;
    d["damping"] = f.fit.damping;
    d["frequency_hz"] = f.fit.frequency_hz;
    d["decay_time_s"] = f.fit.decay_time_s;
    d["feasible"] = f.fit.feasible;
    d["converged"] = f.fit.converged;
    d["message"] = f.fit.message;
    out.append(d);
  }
  return out;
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
  m.def("identify", &identify, py::arg("frequency_hz"), py::arg("decay_time_s"), py::arg("node_counts"),
        py::arg("total_length"), py::arg("total_mass"),
        "Chapter 6's identification (as `whip fit`): a uniform whip's k, b from its lowest mode's frequency [Hz] "
        "and decay time [s], for each N. One dict per N: stiffness, damping, the fitted mode, converged, message.");
}

}  // namespace whip::python
