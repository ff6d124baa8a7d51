// The identification studies as Python calls, the GIL released while they run:
// section 5.2.2's spectra (figure 5-2), chapter 6's k, b fit (table 6.1) and
// its decay fit (figure 6-5).
#include <memory>
#include <optional>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "core/error.hpp"
#include "apps/studies/decay_study.hpp"
#include "apps/studies/identification.hpp"
#include "apps/studies/spectrum_study.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::python {
namespace {

py::list identify(double frequency_hz, double decay_time_s, const std::vector<int>& node_counts,
                  double total_length, double total_mass) {
  if (node_counts.empty()) throw InputError("node_counts is empty: expected a list of whip node counts N >= 1");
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
    nlohmann::json j = to_json(f.fit);  // as `whip fit --json`
    j["nodes"] = f.nodes;
    j["message"] = f.fit.message;  // empty when converged
    out.append(json_result("Identification", j));
  }
  return out;
}

// As `whip decay-fit --json`'s, with the decay rate, and an undamped decay time inf (not None).
py::object damped_sine(const DampedSine& d) {
  nlohmann::json j = to_json(d);
  j["decay_rate"] = d.decay_rate;
  if (j["decay_time_s"].is_null()) j["decay_time_s"] = d.decay_time();
  return json_result("DampedSine", j);
}

py::object decay_study(const std::shared_ptr<PyModel>& model, std::optional<double> tip_offset,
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
  return make_result("DecayStudy", d);
}

py::object peak(const std::optional<SpectralPeak>& p) {
  if (!p) return py::none();
  nlohmann::json j = to_json(*p);  // as `whip spectrum --json`'s, its amplitude also as magnitude
  j["magnitude"] = p->magnitude;
  return json_result("SpectralPeak", j);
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
    out.append(make_result("SpectrumRun", d));
  }
  return out;
}

}  // namespace

void bind_identification(py::module_& m) {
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
  m.def("decay_study", &decay_study, py::arg("model") = nullptr, py::kw_only(), py::arg("tip_offset") = py::none(),
        py::arg("angle") = py::none(), py::arg("duration") = 20.0, py::arg("sample_rate") = 500.0,
        py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4,
        "Figure 6-5 (as `whip decay-fit`): a planar whip on the fixed pivot (default: the fitted whip) released "
        "with its tip tip_offset m out (default 0.2) or from `angle`; eq. 6.1 fitted to the tip's x(t). Returns t, "
        "tip_x, fft_peak_hz, start, fit (amplitude, decay_rate, decay_time_s, frequency_hz, phase), rms_residual, "
        "converged, and the lowest linear mode (linear_frequency_hz, linear_decay_time_s).");
}

}  // namespace whip::python
