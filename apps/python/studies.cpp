// The studies (apps/studies) as Python calls, the GIL released while they run.
// Chapter 4's energy study (figures 4-4, 4-5) and work-precision study, section 5.2.2's spectra (figure
// 5-2), chapter 6's k, b identification (table 6.1) and its decay fit (figure 6-5).
#include <memory>
#include <optional>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include <whip/core/error.hpp>
#include <whip/studies/decay_study.hpp>
#include <whip/studies/energy_study.hpp>
#include <whip/studies/identification.hpp>
#include <whip/studies/spectrum_study.hpp>
#include <whip/studies/work_precision_study.hpp>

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

py::dict damped_sine(const DampedSine& d) {
  py::dict out;
  out["amplitude"] = d.amplitude;
  out["decay_rate"] = d.decay_rate;
  out["decay_time_s"] = d.decay_time();
  out["frequency_hz"] = d.frequency_hz;
  out["phase"] = d.phase;
  return out;
}

py::dict decay_study(const std::shared_ptr<PyModel>& model, std::optional<double> tip_offset,
                     std::optional<double> angle, double duration, double sample_rate, const std::string& integrator,
                     double dt) {
  studies::DecayStudyOptions o;
  o.model = model ? model->config : preset("fitted");
  o.tip_offset = tip_offset;
  o.angle = angle;
  o.experiment.duration = duration;
  o.experiment.sample_rate = sample_rate;
  o.integrator = integrator_options(integrator, dt, 1e-8, 1e-10);
  studies::DecayStudyResult r;
  {
    py::gil_scoped_release release;
    r = studies::run_decay_study(o);
  }
  const DecayExperimentResult& e = r.result;
  py::dict d;
  d["t"] = e.time;
  d["tip_x"] = e.tip_x;
  d["angle"] = r.angle;
  d["tip_offset"] = r.tip_offset;
  d["fft_peak_hz"] = e.fft_peak_hz;
  d["start"] = damped_sine(e.fit.start);
  d["fit"] = damped_sine(e.fit.fit);
  d["rms_residual"] = e.fit.rms_residual;
  d["converged"] = e.fit.converged;
  d["message"] = e.fit.message;
  d["linear_frequency_hz"] = e.linear_frequency_hz;
  d["linear_decay_time_s"] = e.linear_decay_time_s;
  d["wall_s"] = e.wall_s;
  return d;
}

py::object peak(const std::optional<SpectralPeak>& p) {
  if (!p) return py::none();
  py::dict d;
  d["frequency_hz"] = p->frequency_hz;
  d["bin_frequency_hz"] = p->bin_frequency_hz;
  d["magnitude"] = p->magnitude;
  return std::move(d);
}

py::list spectrum_study(const std::shared_ptr<PyModel>& model, const std::vector<double>& dampings, double duration,
                        double segment_start, double segment_end, int padded_length, const std::string& integrator,
                        double dt) {
  if (!model) throw InputError("model: expected a whip.Model (a planar chain on the fixed pivot)");
  studies::SpectrumStudyOptions o;
  o.runs = studies::damping_runs(model->config, dampings, false);
  o.integrator = integrator_options(integrator, dt, 1e-8, 1e-10);
  o.experiment.duration = duration;
  o.experiment.segment_start = segment_start;
  o.experiment.segment_end = segment_end;
  o.experiment.padded_length = padded_length;
  std::vector<studies::SpectrumRun> runs;
  {
    py::gil_scoped_release release;
    runs = studies::run_spectrum_study(o);
  }
  py::list out;
  for (const studies::SpectrumRun& run : runs) {
    const SpectrumExperimentResult& r = run.result;
    const Spectrum& sp = r.analysis.spectrum;
    const Eigen::Index bins = sp.magnitude.size();
    py::dict d;
    d["damping"] = run.damping;
    d["t"] = r.time;
    d["angle"] = r.angle;  // q_N
    d["frequency_hz"] = Eigen::VectorXd(Eigen::VectorXd::LinSpaced(bins, 0.0, sp.frequency(bins - 1)));
    d["magnitude"] = sp.magnitude;  // Hann, zero-padded, single-sided amplitude
    d["dominant"] = peak(r.analysis.dominant);
    d["raw"] = peak(r.analysis.raw);
    d["theory_hz"] = r.theory_hz;
    d["theory_decay_s"] = r.theory_decay_s;
    out.append(d);
  }
  return out;
}

py::dict work_precision_run(const WorkPrecisionRun& r) {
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
  return d;
}

py::dict work_precision_study(int nodes, double duration, const std::vector<std::string>& labels,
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
  return d;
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
  m.def("spectrum_study", &spectrum_study, py::arg("model"), py::arg("dampings") = std::vector<double>{},
        py::kw_only(), py::arg("duration") = 300.0, py::arg("segment_start") = 20.0, py::arg("segment_end") = 60.0,
        py::arg("padded_length") = 1 << 20, py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4,
        "Section 5.2.2 (as `whip spectrum`): the planar chain on the fixed pivot excited by eq. 4.1, q_N recorded "
        "at 500 Hz, the segment Hann-windowed and zero-padded. One dict per damping (none given: the model's own): "
        "t, angle, frequency_hz, magnitude, dominant and raw peaks, theory_hz (the linear modes).");
  m.def("work_precision_study", &work_precision_study, py::kw_only(), py::arg("nodes") = 10,
        py::arg("duration") = 3.0, py::arg("labels") = std::vector<std::string>{},
        py::arg("dts") = std::vector<double>{}, py::arg("rtols") = std::vector<double>{},
        py::arg("reference_dt") = 1e-5, py::arg("target") = 1e-6, py::arg("repeats") = 3,
        "The work-precision study (as `whip integrators`): chapter 4's release case (N nodes, T s) by each scheme "
        "(labels: semi-implicit-euler, symplectic, rk4, cvode-bdf, cvode-adams; default all) at the steps dts "
        "(default per scheme) or CVODE tolerances rtols, each run's tip error at T against RK4 at reference_dt. "
        "Returns runs, reference, discrepancy, cheapest (per label, reaching target [m]), best, baseline.");
  m.def("decay_study", &decay_study, py::arg("model") = nullptr, py::kw_only(), py::arg("tip_offset") = py::none(),
        py::arg("angle") = py::none(), py::arg("duration") = 20.0, py::arg("sample_rate") = 500.0,
        py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4,
        "Figure 6-5 (as `whip decay-fit`): a planar whip on the fixed pivot (default: the fitted whip) released "
        "with its tip tip_offset m out (default 0.2) or from `angle`; eq. 6.1 fitted to the tip's x(t). Returns t, "
        "tip_x, fft_peak_hz, start, fit (amplitude, decay_rate, decay_time_s, frequency_hz, phase), rms_residual, "
        "converged, and the lowest linear mode (linear_frequency_hz, linear_decay_time_s).");
}

}  // namespace whip::python
