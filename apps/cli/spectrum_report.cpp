#include "apps/cli/spectrum_report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/cli/plot_script.hpp"
#include "optimize/signal/signal_json.hpp"

namespace whip::cli {
namespace {

constexpr PlotKind kSpectrumPlot{"out/spectrum", "spectrum", "plot_spectrum.py"};

// `reference`: the dominant peak's amplitude, for relative_amplitude.
nlohmann::json peak_json(const std::optional<SpectralPeak>& p, double reference) {
  if (!p) return nullptr;
  nlohmann::json j = to_json(*p);
  j["relative_amplitude"] = reference > 0.0 ? p->magnitude / reference : 0.0;
  return j;
}

}  // namespace

nlohmann::json spectrum_run_json(const studies::SpectrumRun& run) {
  const SpectrumExperimentResult& r = run.result;
  const SegmentAnalysis& a = r.analysis;
  nlohmann::json modes = nlohmann::json::array();
  const double reference = a.dominant ? a.dominant->magnitude : 0.0;
  for (const ModePeak& m : a.mode_peaks)
    modes.push_back(
        {{"theory_hz", m.theory_hz}, {"decay_time_s", finite_or_null(m.decay_time_s)}, {"peak", peak_json(m.peak, reference)}});
  nlohmann::json j = {{"damping", run.damping},
                      {"lowest_theory_hz", r.theory_hz.empty() ? nlohmann::json() : nlohmann::json(r.theory_hz[0])},
                      {"dominant_hz", a.dominant ? nlohmann::json(a.dominant->frequency_hz) : nlohmann::json()},
                      {"dominant_amplitude", a.dominant ? nlohmann::json(a.dominant->magnitude) : nlohmann::json()},
                      {"raw_bin_hz", a.raw ? nlohmann::json(a.raw->bin_frequency_hz) : nlohmann::json()},
                      {"raw_bin_index", a.raw ? nlohmann::json(a.raw->bin) : nlohmann::json()},
                      {"modes", modes},
                      {"steps", r.stats.steps},
                      {"evaluations", r.stats.evaluations},
                      {"wall_s", r.wall_s}};
  if (a.dominant && !r.theory_hz.empty()) j["dominant_minus_theory_hz"] = a.dominant->frequency_hz - r.theory_hz[0];
  if (a.fit) j["damped_sine_fit"] = to_json(*a.fit);
  return j;
}

void print_spectrum_run(const studies::SpectrumRun& run) {
  const SpectrumExperimentResult& r = run.result;
  const SegmentAnalysis& a = r.analysis;
  fmt::print("\nb = {:g} N m s/rad ({} steps, {:.2f} s)\n", run.damping, r.stats.steps, r.wall_s);
  if (a.dominant) {
    fmt::print("  dominant peak   {:.6f} Hz (refined), amplitude {:.4g} rad\n", a.dominant->frequency_hz,
               a.dominant->magnitude);
    if (!r.theory_hz.empty())
      fmt::print("  lowest mode     {:.6f} Hz (linear theory): difference {:+.2e} Hz\n", r.theory_hz[0],
                 a.dominant->frequency_hz - r.theory_hz[0]);
  }
  if (a.raw)
    fmt::print("  raw bin         {:.6f} Hz = {} x {:.6g} Hz (unpadded, rectangular)\n", a.raw->bin_frequency_hz,
               a.raw->bin, a.raw_spectrum.bin_hz());
  fmt::print("  {:>4}  {:>12}  {:>12}  {:>12}  {:>15}  {:>12}\n", "mode", "theory [Hz]", "decay [s]", "peak [Hz]",
             "amplitude [rad]", "/ dominant");
  for (std::size_t i = 0; i < a.mode_peaks.size(); ++i) {
    const ModePeak& m = a.mode_peaks[i];
    const std::string tau = std::isfinite(m.decay_time_s) ? fmt::format("{:.5g}", m.decay_time_s) : "undamped";
    const std::string f = m.peak ? fmt::format("{:.6f}", m.peak->frequency_hz) : "none";
    const std::string amp = m.peak ? fmt::format("{:.4g}", m.peak->magnitude) : "-";
    const std::string rel = m.peak && a.dominant ? fmt::format("{:.3g}", m.peak->magnitude / a.dominant->magnitude) : "-";
    fmt::print("  {:>4}  {:>12.6f}  {:>12}  {:>12}  {:>15}  {:>12}\n", i + 1, m.theory_hz, tau, f, amp, rel);
  }
  if (a.fit) {
    const DampedSine& c = a.fit->fit;
    const std::string tau = std::isfinite(c.decay_time()) ? fmt::format("{:.5g} s", c.decay_time()) : "undamped";
    fmt::print("  eq. 6.1 fit     f {:.6f} Hz, tau {}, C {:.4g} rad, phi {:.4f} rad (rms {:.3g}{})\n",
               c.frequency_hz, tau, c.amplitude, c.phase, a.fit->rms_residual,
               a.fit->converged ? "" : ", not converged: " + a.fit->message);
  }
}

// Figure 5-2: per run the record and the spectrum as CSV, the summary as JSON, then the script.
std::string plot_spectrum(const std::string& arg, const nlohmann::json& summary, const std::vector<studies::SpectrumRun>& runs) {
  const PlotTarget target = plot_target(arg, kSpectrumPlot);
  nlohmann::json data = summary;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SpectrumExperimentResult& r = runs[i].result;
    const std::string series = target.data(fmt::format("_run{}_series.csv", i + 1)).string();
    const std::string spectrum = target.data(fmt::format("_run{}_spectrum.csv", i + 1)).string();
    const std::string raw = target.data(fmt::format("_run{}_raw.csv", i + 1)).string();
    write_columns(series, {"t", "angle"}, {&r.time, &r.angle});
    // Up to a quarter above the highest mode (at least 2 Hz), not the whole Nyquist band.
    const double top = r.theory_hz.empty() ? 2.0 : std::max(2.0, 1.25 * r.theory_hz.back());
    for (const auto& [path, s] : {std::pair{spectrum, &r.analysis.spectrum}, std::pair{raw, &r.analysis.raw_spectrum}}) {
      const Eigen::Index bins = std::min<Eigen::Index>(s->magnitude.size(), static_cast<Eigen::Index>(top / s->bin_hz()) + 1);
      const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(bins, 0.0, static_cast<double>(bins - 1) * s->bin_hz());
      const Eigen::VectorXd m = s->magnitude.head(bins);
      write_columns(path, {"frequency_hz", "amplitude"}, {&f, &m});
    }
    data["runs"][i]["theory_hz"] = r.theory_hz;
    data["runs"][i]["files"] = {{"series", series}, {"spectrum", spectrum}, {"raw", raw}};
  }
  return draw_plot(target, kSpectrumPlot, data);
}

const PlotKind& spectrum_plot_kind() { return kSpectrumPlot; }

}  // namespace whip::cli
