"""whip.Simulator (apps/python/stepper.cpp): stepping from Python against the
C++ runs it must reproduce, `whip simulate`'s CSV and task.evaluate's L*, and
a controller written in Python against the built-in impedance controller."""
import math
import os
import subprocess

import numpy as np
import pytest

import whip

WHIP_EXE = os.environ.get("WHIP_EXE", "whip")


def csv_list(v):
    return ",".join(f"{x:.17g}" for x in v)


def read_csv(path):
    lines = [line for line in open(path) if not line.startswith("#")]
    return lines[0].strip().split(","), np.loadtxt(lines[1:], delimiter=",", ndmin=2)


@pytest.mark.parametrize("integrator, dt", [("semi-implicit-euler", 1e-4), ("rk4", 2e-4), ("symplectic", 1e-3)])
def test_step_with_zero_torque_matches_whip_simulate(tmp_path, integrator, dt):
    model = whip.Model.preset("short", arm="planar")
    rng = np.random.default_rng(7)
    q0, qd0 = rng.uniform(-0.5, 0.5, model.nv), rng.uniform(-1, 1, model.nv)
    out = tmp_path / "sim.csv"
    subprocess.run([WHIP_EXE, "simulate", "--whip", "short", "--arm", "planar", f"--q={csv_list(q0)}",
                    f"--qd={csv_list(qd0)}", "--duration", "0.3", "--sample-rate", "50", "--integrator", integrator,
                    "--dt", f"{dt:g}", "--out", str(out), "--quiet"], check=True)
    names, rows = read_csv(out)
    nv = model.nv
    assert names[1:1 + nv] == model.configuration_names and len(rows) == 16
    sim = whip.Simulator(model, integrator=integrator, dt=dt, q0=q0, qd0=qd0)
    per_sample = round(0.02 / dt)
    zero = np.zeros(nv)
    for j, row in enumerate(rows):
        if j:
            for _ in range(per_sample):
                sim.step(zero)
        assert sim.t == pytest.approx(row[0], abs=1e-12)
        np.testing.assert_allclose(sim.q, row[1:1 + nv], rtol=0, atol=1e-12)
        np.testing.assert_allclose(sim.qd, row[1 + nv:1 + 2 * nv], rtol=0, atol=1e-12)
        np.testing.assert_allclose(whip.tip_position(model, sim.q), row[-3:], rtol=0, atol=1e-12)


def test_cvode_steps_agree_with_whip_simulate_to_its_tolerance(tmp_path):
    # CVODE picks its own steps (its first from the first output time), so step-by-step
    # outputs agree with the sampled run to the solver's tolerance, not bitwise.
    model = whip.Model.preset("short")
    q0 = np.full(model.nv, 0.1)
    out = tmp_path / "sim.csv"
    subprocess.run([WHIP_EXE, "simulate", "--whip", "short", f"--q={csv_list(q0)}", "--duration", "0.2",
                    "--sample-rate", "10", "--integrator", "cvode", "--out", str(out), "--quiet"], check=True)
    _, rows = read_csv(out)
    sim = whip.Simulator(model, integrator="cvode", dt=1e-3, q0=q0)
    for _ in range(200):
        sim.step()
    np.testing.assert_allclose(sim.q, rows[-1, 1:1 + model.nv], atol=1e-6)


def test_state_get_set_and_run():
    model = whip.Model.preset("short")
    sim = whip.Simulator(model, integrator="rk4", dt=1e-4)
    np.testing.assert_array_equal(sim.q, model.neutral())
    q0 = np.linspace(0.1, 0.3, model.nv)
    sim.set_state(q0, t=0.5)
    sim.run(0.05)
    state = sim.state
    assert state["t"] == pytest.approx(0.55) and sim.stats["steps"] == 500
    other = whip.Simulator(model, integrator="rk4", dt=1e-4)
    other.set_state(**state)  # a State is a mapping of t, q, qd
    other.run(0.01)
    sim.run(0.01)
    np.testing.assert_array_equal(other.q, sim.q)
    np.testing.assert_array_equal(other.qd, sim.qd)
    with pytest.raises(ValueError, match="qd has size 3: expected nv"):
        sim.set_state(q0, np.zeros(3))
    with pytest.raises(ValueError, match="tau has size 2"):
        sim.step(np.zeros(2))


def test_divergence_raises_numerical_error_and_set_state_restarts():
    model = whip.Model.preset("short")
    sim = whip.Simulator(model, dt=1e-3)
    with pytest.raises(whip.NumericalError, match="t = "):
        for _ in range(1000):
            sim.step(np.full(model.nv, 1e9))
    with pytest.raises(ValueError, match="set_state"):
        sim.step()
    sim.set_state()
    sim.step()
    assert sim.t == pytest.approx(1e-3)


@pytest.mark.parametrize("integrator", ["rk4", "cvode"])
def test_an_exception_in_the_controller_is_raised_as_itself(integrator):
    model = whip.Model.preset("short")
    calls = []

    def controller(t, q, qd):
        calls.append(t)
        if t > 0.0025:
            raise KeyError("stop here")
        return np.zeros(model.nv)

    sim = whip.Simulator(model, controller, integrator=integrator, dt=1e-3)
    with pytest.raises(KeyError, match="stop here"):
        for _ in range(10):
            sim.step()
    assert calls and max(calls) > 0.0025
    sim.set_state()
    with pytest.raises(ValueError, match="size 1: expected nv"):
        whip.Simulator(model, lambda t, q, qd: np.zeros(1)).step()


FITTED = whip.thesis_optimum("planar", "fitted")["params"]


def test_stepping_the_task_controller_reproduces_evaluate():
    # task.evaluate's L*: the minimum over the steps of |tip - target|, the state after step k at time k h.
    task = whip.Task("planar", duration=1.5)
    sim = task.simulator(FITTED)
    model, target = task.model, task.target
    steps = round(task.duration / task.dt)
    best, k_best = np.linalg.norm(whip.tip_position(model, sim.q) - target), 0
    for k in range(1, steps + 1):
        sim.step()
        d = np.linalg.norm(whip.tip_position(model, sim.q) - target)
        if d < best:
            best, k_best = d, k
    e = task.evaluate(FITTED)
    assert best == pytest.approx(e["L_star"], abs=1e-15)
    assert k_best * task.dt == pytest.approx(e["t_star"], abs=1e-12)


def python_impedance(task, params):
    """Eq. 7.1 in numpy: tau = K (phi - theta) + B (phid - thetad) + tau_G, only tau_G before t0, with
    eq. 7.2's gains, the minimum-jerk phi (eq. 7.5) and eq. 7.3's gravity compensation from point Jacobians."""
    model = task.model
    K = np.array([[29.50, 14.30], [14.30, 39.30]])
    B = 0.1 * K
    phi_i, phi_f, D = np.asarray(params[:2]), np.asarray(params[2:4]), params[4]
    t0 = task.activation_time
    arms = model.arm_bodies
    loads = [(b, model.body_com[b], model.body_mass[b]) for b in arms]
    loads.append((arms[-1], model.hand_offset, model.whip_mass))
    g = model.gravity

    def controller(t, q, qd):
        tau = np.zeros(model.nv)
        for body, local, mass in loads:
            tau[:2] += whip.point_jacobian(model, q, body, local)[:, :2].T @ (-mass * g)
        if t < t0:
            return tau
        u = min(max((t - t0) / D, 0.0), 1.0)
        s, ds = 10 * u**3 - 15 * u**4 + 6 * u**5, (30 * u**2 - 60 * u**3 + 30 * u**4) / D
        phi, phid = phi_i + (phi_f - phi_i) * s, (phi_f - phi_i) * ds
        tau[:2] += K @ (phi - q[:2]) + B @ (phid - qd[:2])
        return tau

    return controller


@pytest.mark.parametrize("integrator, dt", [("semi-implicit-euler", 1e-4), ("rk4", 1e-4)])
def test_a_python_controller_equals_the_built_in_impedance_controller(integrator, dt):
    task = whip.Task("planar")
    builtin = task.simulator(FITTED, integrator=integrator, dt=dt)
    ours = whip.Simulator(task.model, python_impedance(task, FITTED), integrator=integrator, dt=dt,
                          q0=task.controller(FITTED).initial_state)
    np.testing.assert_array_equal(ours.q, builtin.q)
    ctrl = task.controller(FITTED)
    for t in (0.05, 0.3, 0.6):  # before t0, during and after the movement's middle
        q = builtin.q + 0.01 * np.arange(task.model.nv)
        qd = np.linspace(-1, 1, task.model.nv)
        np.testing.assert_allclose(python_impedance(task, FITTED)(t, q, qd), ctrl(t, q, qd), rtol=0, atol=1e-12)
    for _ in range(round(1.2 / dt)):  # through the movement (t0 = 0.1 s, D = 0.81 s) and after
        builtin.step()
        ours.step()
    np.testing.assert_allclose(ours.q, builtin.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ours.qd, builtin.qd, rtol=0, atol=1e-12)


def test_the_task_controller_as_a_python_callable_is_bitwise_the_built_in_one():
    task = whip.Task("planar")
    ctrl = task.controller(FITTED)
    builtin = whip.Simulator(task.model, ctrl, integrator="rk4", dt=1e-4)
    wrapped = whip.Simulator(task.model, lambda t, q, qd: ctrl(t, q, qd), integrator="rk4", dt=1e-4,
                             q0=ctrl.initial_state)
    for _ in range(3000):
        builtin.step()
        wrapped.step()
    np.testing.assert_array_equal(wrapped.q, builtin.q)
    assert ctrl.breakpoints == pytest.approx([0.1, 0.1 + FITTED[4]])
    z = ctrl.zero_torque(0.1 + FITTED[4])
    np.testing.assert_allclose(z["phi"], FITTED[2:4], atol=1e-15)


def test_cvode_steps_the_task_controller_across_its_breakpoints():
    # CVODE stops at the movement's start and end (the controller's breakpoints); stepped by dt it
    # agrees with the evaluation's own CVODE run to the solver's tolerance (measured: 1.8e-10 m).
    task = whip.Task("planar", integrator="cvode", dt=1e-3)
    sim = task.simulator(FITTED)
    assert sim.integrator == "cvode" and sim.controller.breakpoints == pytest.approx([0.1, 0.1 + FITTED[4]])
    best = np.inf
    for _ in range(3000):
        sim.step()
        best = min(best, np.linalg.norm(whip.tip_position(task.model, sim.q) - task.target))
    assert best == pytest.approx(task.evaluate(FITTED)["L_star"], abs=1e-8)


def test_every_integrator_of_the_cli_steps():
    model = whip.Model.preset("short")
    q0 = np.full(model.nv, 0.2)
    ends = {}
    for name, kw in [("semi-implicit-euler", {}), ("symplectic", {}), ("rk4", {}), ("cvode", {}),
                     ("cvode-adams", {"adams": True})]:
        sim = whip.Simulator(model, integrator=name.split("-adams")[0], dt=1e-4, q0=q0, **kw)
        sim.run(0.2)
        ends[name] = whip.tip_position(model, sim.q)
    for name, tip in ends.items():  # all the same motion, to each scheme's error at h = 1e-4
        np.testing.assert_allclose(tip, ends["rk4"], atol=1e-4, err_msg=name)
    with pytest.raises(ValueError, match="integrator"):
        whip.Simulator(model, integrator="euler")
