// whip.Task: the whip-targeting task (thesis ch. 7, 8) through the studies'
// set-up (apps/studies/task_study.hpp): evaluate, and optimize with a progress
// callback. Both release the GIL; the callback takes it back for each call.
#include <exception>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "apps/python/module.hpp"
#include "apps/python/task.hpp"
#include "optimize/result_json.hpp"
#include "optimize/task_settings.hpp"
#include "optimize/thesis_data.hpp"
#include "apps/studies/landscape_study.hpp"
#include "apps/studies/study_json.hpp"
#include "apps/studies/task_study.hpp"

namespace whip::python {
namespace {

std::shared_ptr<PyTask> make(const std::string& kind_name, const std::shared_ptr<PyModel>& model,
                             std::optional<Vec3> target, int target_index, double duration, double activation_time,
                             const std::string& integrator, double dt, const std::string& movement,
                             const std::string& accuracy) {
  studies::TaskSetupOptions o;
  o.kind = parse_task_kind(kind_name);
  o.model = model ? model->config : studies::fitted_task_model(o.kind);
  o.target = target;
  o.target_index = target_index;
  o.duration = duration;
  o.activation_time = activation_time;
  o.integrator = integrator_options(integrator, dt, 1e-8, 1e-10);
  o.movement = parse_movement_family(movement);
  o.accuracy = parse_task_accuracy(accuracy);
  if (o.accuracy == TaskAccuracy::converged && (integrator != "semi-implicit-euler" || dt != 1e-4))
    throw InputError("accuracy 'converged' chooses its own integrator (RK4 or imex at the model's step): expected "
                     "the default integrator and dt with it");
  auto t = std::make_shared<PyTask>();
  t->options = o;
  t->setup = studies::make_task(o);
  t->model = model ? model : std::make_shared<PyModel>(o.model);
  return t;
}

// The trajectory of evaluate_task (its CSV's columns): column name -> numpy array, one entry per sample.
py::object trajectory_result(const studies::TaskTrajectory& tr) {
  const auto cols = static_cast<Eigen::Index>(tr.columns.size());
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> rows(
      tr.values.data(), static_cast<Eigen::Index>(tr.rows), cols);
  py::dict d;
  for (Eigen::Index c = 0; c < cols; ++c) d[py::str(tr.columns[static_cast<std::size_t>(c)])] = Eigen::VectorXd(rows.col(c));
  return make_result("Trajectory", d);
}

py::object evaluate(const PyTask& t, const Eigen::VectorXd& params, bool trajectory, double trajectory_rate) {
  t.task().check_parameters(params);
  TaskEvaluation e;
  studies::TaskTrajectory tr;
  {
    py::gil_scoped_release release;
    e = trajectory ? studies::evaluate_task(t.task(), params, tr, trajectory_rate).evaluation : t.task().evaluate(params);
  }
  py::dict d = json_items(to_json(e));  // the keys of `whip evaluate --json`'s evaluation
  d["provenance"] = provenance_result(make_provenance(task_settings_text(t.task())));
  if (trajectory) d["trajectory"] = trajectory_result(tr);
  return make_result("TaskEvaluation", d);
}

// robust={"statistic": "mean"|"worst", "draws", "noise" [rad], "noise_duration" [s], "seed"}
// (optimize/robust_objective.hpp); absent keys keep RobustOptions' defaults, unknown ones are a ValueError.
RobustOptions robust_options(const py::dict& d) {
  RobustOptions r;
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key);
    if (k == "statistic") r.statistic = parse_robust_statistic(value.cast<std::string>());
    else if (k == "draws") r.draws = value.cast<int>();
    else if (k == "noise") r.noise.angles = value.cast<double>();
    else if (k == "noise_duration") r.noise.durations = value.cast<double>();
    else if (k == "seed") r.seed = value.cast<std::uint64_t>();
    else
      throw InputError(fmt::format("robust key '{}': expected statistic, draws, noise, noise_duration or seed", k));
  }
  r.validate();
  return r;
}

py::object optimize(const PyTask& t, int evaluations, const std::string& algorithm, unsigned seed,
                  std::optional<Eigen::VectorXd> x0, const std::string& polish, int polish_evaluations,
                  const std::string& out_dir, const std::function<void(int, double)>& progress, int threads,
                  int population, std::optional<py::dict> robust) {
  studies::TaskOptimizationOptions o;
  if (robust) o.robust = robust_options(*robust);
  o.optimizer.algorithm = algorithm;
  o.optimizer.max_evaluations = evaluations;
  o.optimizer.seed = seed;
  o.optimizer.population = population;
  o.threads = threads;
  o.polish.algorithm = polish;
  o.polish.evaluations = polish.empty() ? 0 : polish_evaluations;
  if (x0) o.x0 = *x0;
  o.out_dir = out_dir;
  // The callback runs with the GIL held; its first exception (KeyboardInterrupt
  // included) stops further calls and is raised when the optimisation returns.
  std::exception_ptr callback_error;
  std::function<void(int, double)> report;
  if (progress)
    report = [&](int index, double best) {
      py::gil_scoped_acquire acquire;
      if (callback_error) return;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        progress(index, best);
      } catch (...) {
        callback_error = std::current_exception();
      }
    };
  studies::TaskOptimization r;
  {
    py::gil_scoped_release release;
    r = studies::optimize_task(t.task(), o, report);
  }
  if (callback_error) std::rethrow_exception(callback_error);
  py::dict d = json_items(studies::to_json(r, t.task(), o));  // as `whip optimize --json`
  d["failed"] = r.failed;  // its failed_evaluations, by the name Python gave it first
  d["best"] = json_result("TaskEvaluation", to_json(r.best));
  d["provenance"] = provenance_result(r.provenance);  // a Result, as best.json's
  return make_result("TaskOptimization", d);
}

// A slice of the landscape (section 7.5) through `centre` over two parameters.
py::object landscape(const PyTask& t, const std::string& param_a, const std::string& param_b,
                   const Eigen::VectorXd& centre, double half_width, double step, int threads) {
  studies::LandscapeStudyOptions o;
  o.task = t.options;
  o.slice = studies::LandscapeSlice{centre, param_a, param_b, half_width};
  o.step = step;
  o.threads = threads;
  studies::LandscapeStudyResult r;
  {
    py::gil_scoped_release release;
    r = studies::run_landscape_study(o);
  }
  const studies::LandscapeRun& run = r.runs.front();
  const auto na = static_cast<Eigen::Index>(r.grid.a.size()), nb = static_cast<Eigen::Index>(r.grid.b.size());
  Eigen::MatrixXd L(na, nb), t_star(na, nb);
  for (Eigen::Index i = 0; i < na; ++i)
    for (Eigen::Index j = 0; j < nb; ++j) {
      const auto k = static_cast<std::size_t>(i * nb + j);
      L(i, j) = run.result.L[k];
      t_star(i, j) = run.result.t_star[k];
    }
  py::dict d;
  d["a"] = r.grid.a;
  d["b"] = r.grid.b;
  d["L"] = L;  // L[i, j] at (a[i], b[j]), the other parameters at the centre
  d["t_star"] = t_star;
  d["failed"] = run.result.failed;
  d["L_min"] = run.L_min;
  d["argmin"] = run.argmin;
  d["threads"] = r.threads;
  return make_result("Landscape", d);
}

}  // namespace

void bind_task(py::module_& m) {
  py::class_<PyTask, std::shared_ptr<PyTask>>(m, "Task", "The whip-targeting task (thesis ch. 7 planar, ch. 8 spatial).")
      .def(py::init(&make), py::arg("kind") = "planar", py::arg("model") = nullptr, py::arg("target") = py::none(),
           py::arg("target_index") = 1, py::arg("duration") = 3.0, py::arg("activation_time") = 0.1,
           py::arg("integrator") = "semi-implicit-euler", py::arg("dt") = 1e-4, py::arg("movement") = "single",
           py::arg("accuracy") = "thesis",
           "kind 'planar' or 'spatial'; model: a Model with that arm (default: the fitted whip, table 6.1); target "
           "(x, y, z) [m] (default 0.01 m beyond full reach; spatial: table 8.2's target_index 1, 2, 3); T, t0 [s]; "
           "movement 'single', 'two' or 'oscillation'; accuracy 'thesis' (L* the minimum over the steps) or "
           "'converged' (L* in continuous time on RK4, or the IMEX scheme where the dampers are stiff, at the model's "
           "step; within 0.05 mm of CVODE).")
      .def_property_readonly("parameter_names", [](const PyTask& t) { return t.task().parameter_names(); })
      .def_property_readonly("lower", [](const PyTask& t) { return t.task().space().lower; })
      .def_property_readonly("upper", [](const PyTask& t) { return t.task().space().upper; })
      .def_property_readonly("target", [](const PyTask& t) { return Eigen::VectorXd(t.task().options().target); })
      .def_property_readonly("model_description", [](const PyTask& t) { return t.setup.model_description; })
      .def_property_readonly("kind", [](const PyTask& t) { return std::string(to_string(t.task().kind())); })
      .def_property_readonly("movement", [](const PyTask& t) { return std::string(to_string(t.task().space().family)); })
      .def_property_readonly("duration", [](const PyTask& t) { return t.task().options().duration; })
      .def_property_readonly("activation_time", [](const PyTask& t) { return t.task().options().activation_time; })
      .def_property_readonly("dt", [](const PyTask& t) { return t.task().options().integrator.dt; })
      .def_property_readonly("accuracy", [](const PyTask& t) { return std::string(to_string(t.task().options().accuracy)); })
      .def_property_readonly("integrator",
                             [](const PyTask& t) { return std::string(to_string(t.task().options().integrator.kind)); })
      .def("__repr__", [](const PyTask& t) {
        const WhipTask& task = t.task();
        return fmt::format("<whip.Task {} ({} movement, {} parameters), T = {:g} s, t0 = {:g} s, {} at dt = {:g}: {}>",
                           to_string(task.kind()), to_string(task.space().family), task.parameter_count(),
                           task.options().duration, task.options().activation_time,
                           to_string(task.options().integrator.kind), task.options().integrator.dt,
                           t.setup.model_description);
      })
      .def("evaluate", &evaluate, py::arg("params"), py::kw_only(), py::arg("trajectory") = false,
           py::arg("trajectory_rate") = 100.0,
           "One movement: a Result with L_star [m] (closest tip-to-target distance), t_star [s], "
           "L_star_continuous, t_star_continuous, tip_at_min, ok, message, cause, failure_time, steps. With "
           "trajectory=True also `trajectory`: the motion sampled at trajectory_rate Hz, a Result mapping each "
           "column of `whip evaluate --out`'s CSV (t, theta_j, phi_j, tau_j, elbow_x, ..., tip_x, tip_vx, "
           "target_x, q_1, ...) to a numpy array (up to the failure when it fails).")
      .def("optimize", &optimize, py::arg("evaluations") = 600, py::arg("algorithm") = "direct-l",
           py::arg("seed") = 0u, py::arg("x0") = py::none(), py::arg("polish") = "", py::arg("polish_evaluations") = 0,
           py::arg("out_dir") = "", py::arg("progress") = nullptr, py::arg("threads") = 1, py::arg("population") = 0,
           py::arg("robust") = py::none(),
           "Minimise L* within the movement family's bounds (NLopt, or the batch-parallel cmaes, pso, gaco: each "
           "generation's `population` points (0: the default) evaluated on `threads` threads (0: all cores), the "
           "result the same for any thread count). progress(index, best_L) is called after every "
           "evaluation. With out_dir: evaluations.csv and best.json there. robust={'statistic': 'mean' or 'worst', "
           "'draws': 16, 'noise': 0.01, 'noise_duration': 0.01, 'seed': 0}: minimise that statistic over "
           "motor-noise draws instead, the draws on `threads` threads (docs/results.md). Returns L_star, params, "
           "names, evaluations, failed, best_phase, wall_s, threads, best (the evaluation at the optimum), and "
           "robust (statistic, value, draws, failed).");
  m.attr("Task").attr("landscape") = py::cpp_function(
      &landscape, py::is_method(m.attr("Task")), py::arg("param_a"), py::arg("param_b"), py::arg("centre"),
      py::arg("half_width") = 0.1, py::arg("step") = 0.01, py::arg("threads") = 0,
      "A slice of the landscape (section 7.5, as `whip landscape`): L* over param_a x param_b, each centre +- "
      "half_width in steps, clipped to the bounds, the others at the centre; threads <= 0: all cores. Returns a, "
      "b, L (len(a) x len(b)), t_star, failed, L_min, argmin.");
  m.def(
      "thesis_optimum",
      [](const std::string& task, const std::string& whip, int target) {
        return json_result("ThesisOptimum", to_json(thesis_optimum(task, whip, target)));
      },
      py::arg("task") = "planar", py::arg("whip") = "fitted", py::arg("target") = 1,
      "An optimum the thesis reports (tables 7.3, 7.5, 8.2): params and its L_star.");
}

}  // namespace whip::python
