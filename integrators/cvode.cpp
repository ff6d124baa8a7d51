#include "integrators/cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "integrators/direction_chart.hpp"

namespace whip {

namespace {
// Two times that round-off keeps apart (t0 + D against k h, say) are one time:
// CVODE refuses an output time within round-off of its start (CV_TOO_CLOSE),
// and the state cannot change over such a gap.
bool same_time(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return a == b;  // no breakpoint left: +inf
  const double scale = std::max({1.0, std::abs(a), std::abs(b)});
  return std::abs(a - b) <= 64.0 * std::numeric_limits<double>::epsilon() * scale;
}

// CVodeGetReturnFlagName returns a malloc'd string that the caller must free.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name ? name : "unknown CVODE flag";
  std::free(name);
  return s;
}
}  // namespace

struct Cvode::Impl {
  Cvode* self = nullptr;
  IntegratorOptions options;
  int n = 0;   // DOF (nv)
  int ny = 0;  // position coordinates: the state is [y (ny), qd (n), W, W_abs], y = q for hinge trees
               // (ny = n), else the chart's coordinates (ny = chart->size())
  std::unique_ptr<DirectionChart> chart;  // models with direction nodes (integrators/direction_chart.hpp)
  Eigen::VectorXd q_chart;                // the configuration at a chart point (size nq)
  long recentrings = 0;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr, abstol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  bool initialised = false;
  std::vector<double> breakpoints;
  std::size_t next_bp = 0;    // first breakpoint after the current time
  double segment_start = 0.0;
  std::string error;          // the last CVODE or right-hand-side error
  int singular_joint = -1;
  long steps_done = 0, nonlin_done = 0;  // counters of earlier segments (ReInit clears them)

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (abstol) N_VDestroy(abstol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  static int rhs(realtype t, N_Vector yv, N_Vector ydot, void* user) {
    return static_cast<Impl*>(user)->evaluate(t, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydot));
  }
  static int roots(realtype, N_Vector yv, realtype* g, void* user) {
    static_cast<Impl*>(user)->chart->root_functions(N_VGetArrayPointer(yv), g);
    return 0;
  }
  static void on_error(int code, const char* module, const char* function, char* msg, void* user) {
    if (code < 0) static_cast<Impl*>(user)->error = fmt::format("{} {}: {}", module, function, msg);
  }

  int evaluate(double t, const double* yp, double* dp) {
    System& sys = self->system_;
    const Eigen::Map<const Eigen::VectorXd> qd(yp + ny, n);
    if (chart) chart->configuration(yp, q_chart.data());
    const Eigen::Map<const Eigen::VectorXd> q(chart ? q_chart.data() : yp, chart ? q_chart.size() : n);
    if (sys.acceleration(t, q, qd) != Status::ok) {
      singular_joint = sys.data().singular_joint;
      return -1;  // unrecoverable
    }
    const Eigen::VectorXd& qdd = sys.data().qdd;
    if (!qdd.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
    const double P = sys.input_power(t, q, qd, sys.tau());
    if (chart)
      chart->chart_rate(yp, qd.data(), dp);
    else
      Eigen::Map<Eigen::VectorXd>(dp, n) = qd;
    Eigen::Map<Eigen::VectorXd>(dp + ny, n) = qdd;
    dp[ny + n] = P;
    dp[ny + n + 1] = std::abs(P);
    return 0;
  }

  void check(int flag, const char* what) const {
    if (flag < 0) throw NumericalError(fmt::format("CVODE {} failed: {}", what, flag_name(flag)), -1.0, {}, "solver failure");
  }

  // Steps past the breakpoints at or within round-off of t.
  void skip_breakpoints_to(double t) {
    while (next_bp < breakpoints.size() && (breakpoints[next_bp] <= t || same_time(breakpoints[next_bp], t))) ++next_bp;
  }
  double next_breakpoint() const {
    return next_bp < breakpoints.size() ? breakpoints[next_bp] : std::numeric_limits<double>::infinity();
  }
  void begin_segment(double t) {
    segment_start = t;
    self->system_.set_interval(t, next_breakpoint());
    // No tstop past the last breakpoint: a far one keeps an earlier tstop from lingering.
    const double stop = next_breakpoint();
    check(CVodeSetStopTime(mem, std::isfinite(stop) ? stop : std::numeric_limits<double>::max()), "SetStopTime");
  }
  void save_counters() {
    long s = 0, it = 0;
    CVodeGetNumSteps(mem, &s);
    CVodeGetNumNonlinSolvIters(mem, &it);
    steps_done += s;
    nonlin_done += it;
  }
  void restart(double t) {  // at a breakpoint, or a new run
    if (initialised) {
      save_counters();
      check(CVodeReInit(mem, t, y), "ReInit");
    } else {
      check(CVodeInit(mem, rhs, t, y), "Init");
      check(CVodeSVtolerances(mem, options.rtol, abstol), "SVtolerances");
      check(CVodeSetLinearSolver(mem, LS, A), "SetLinearSolver");
      check(CVodeSetUserData(mem, this), "SetUserData");
      check(CVodeSetErrHandlerFn(mem, on_error, this), "SetErrHandlerFn");
      check(CVodeSetMaxNumSteps(mem, options.max_steps), "SetMaxNumSteps");
      if (options.max_step > 0.0) check(CVodeSetMaxStep(mem, options.max_step), "SetMaxStep");
      if (chart) check(CVodeRootInit(mem, chart->roots(), roots), "RootInit");
      initialised = true;
    }
    begin_segment(t);
  }
};

Cvode::Cvode(System system, const IntegratorOptions& options) : Integrator(std::move(system)), impl_(new Impl) {
  Impl& m = *impl_;
  m.self = this;
  m.options = options;
  m.n = m.ny = system_.nv();
  if (model().has_rotations()) {
    m.chart = std::make_unique<DirectionChart>(model());
    m.q_chart = Eigen::VectorXd::Zero(model().nq);
    m.ny = m.chart->size();
  }
  m.breakpoints = system_.inputs().all_breakpoints();
  const int w = m.ny + m.n;  // the work integrals' index
  const sunindextype len = w + 2;
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.y = N_VNew_Serial(len, m.ctx);
  m.abstol = N_VNew_Serial(len, m.ctx);
  m.A = SUNDenseMatrix(len, len, m.ctx);
  m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  m.mem = CVodeCreate(options.adams ? CV_ADAMS : CV_BDF, m.ctx);
  if (!m.y || !m.abstol || !m.A || !m.LS || !m.mem) throw std::runtime_error("CVODE allocation failed");
  double* a = N_VGetArrayPointer(m.abstol);
  for (int i = 0; i < w; ++i) a[i] = options.atol;
  a[w] = a[w + 1] = 1e30;  // work integrals: no error control
}

Cvode::~Cvode() = default;

void Cvode::reset(double t0, const VectorRef& q, const VectorRef& qd) {
  Integrator::reset(t0, q, qd);
  Impl& m = *impl_;
  double* y = N_VGetArrayPointer(m.y);
  if (m.chart)
    m.chart->centre(q_.data(), y);
  else
    Eigen::Map<Eigen::VectorXd>(y, m.n) = q;
  Eigen::Map<Eigen::VectorXd>(y + m.ny, m.n) = qd;
  m.recentrings = 0;
  y[m.ny + m.n] = y[m.ny + m.n + 1] = 0.0;
  m.next_bp = 0;
  m.skip_breakpoints_to(t0);
  m.steps_done = m.nonlin_done = 0;
  m.singular_joint = -1;
  m.error.clear();
  if (m.initialised) {  // a new run on the same solver
    m.check(CVodeReInit(m.mem, t0, m.y), "ReInit");
    m.begin_segment(t0);
  } else {
    m.restart(t0);
  }
}

StepStatus Cvode::advance_to(double t_out) {
  state_changed();  // the solver's state moves, even on a failure
  Impl& m = *impl_;
  double* y = N_VGetArrayPointer(m.y);
  while (t_ < t_out) {
    if (same_time(t_, t_out)) {  // at t_out up to round-off: nothing to integrate
      t_ = t_out;
      break;
    }
    const double bp = m.next_breakpoint();
    const bool to_breakpoint = bp <= t_out || same_time(bp, t_out);  // a breakpoint is never stepped over
    const double target = to_breakpoint ? bp : t_out;
    realtype t_ret = t_;
    const int flag = CVode(m.mem, target, m.y, &t_ret, CV_NORMAL);
    if (flag < 0) {
      if (m.singular_joint >= 0) return singular_at(t_ret, m.singular_joint);
      return failure(StepCode::solver_failure, t_ret, fmt::format("{} ({})", flag_name(flag), m.error));
    }
    if (flag == CV_ROOT_RETURN) {  // a direction node passed its chart's max angle
      t_ = t_ret;
      const bool recentred = m.chart->recentre(y) > 0;
      if (recentred) ++m.recentrings;
      if (to_breakpoint && same_time(t_ret, bp)) {  // the root is the breakpoint, up to round-off
        t_ = bp;
        m.skip_breakpoints_to(bp);
        m.restart(bp);
      } else if (recentred) {
        m.restart(t_ret);
      }
      continue;
    }
    t_ = target;  // the stop time, or the dense output at t_out
    if (to_breakpoint) {
      m.skip_breakpoints_to(bp);
      m.restart(bp);
    }
  }
  if (same_time(t_, t_out)) t_ = t_out;  // a breakpoint round-off past t_out
  const int n = m.n, ny = m.ny;
  if (m.chart)
    m.chart->configuration(y, q_.data());
  else
    q_ = Eigen::Map<const Eigen::VectorXd>(y, n);
  qd_ = Eigen::Map<const Eigen::VectorXd>(y + ny, n);
  work_ = y[ny + n];
  work_abs_ = y[ny + n + 1];
  return check_state(t_, q_, qd_);
}

IntegratorStats Cvode::stats() const {
  IntegratorStats s = Integrator::stats();
  long steps = 0, it = 0;
  if (impl_->initialised) {
    CVodeGetNumSteps(impl_->mem, &steps);
    CVodeGetNumNonlinSolvIters(impl_->mem, &it);
  }
  s.steps = impl_->steps_done + steps;
  s.newton_iterations = impl_->nonlin_done + it;
  s.chart_recentrings = impl_->recentrings;
  return s;
}

}  // namespace whip
