"""The Python module `whip` (apps/python), run by ctest (label python).

Independent evidence beside each module result: the C++ CLI (`whip forward`,
`whip simulate`), hand-derived closed forms for the double pendulum, and the
MuJoCo-confirmed L* of the fitted thesis optimum (docs/mujoco-crosscheck.md:
0.015216 m, MuJoCo 2.2.2 agrees to 1.2e-15 m).
"""
import json
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import whip

G = 9.81
WHIP_EXE = os.environ.get("WHIP_EXE", "whip")


def cli(*args):
    out = subprocess.run([WHIP_EXE, *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def csv_list(v):
    return ",".join(f"{x:.17g}" for x in v)


# ---- the double pendulum's closed forms (Lagrange, relative angles; see tests/test_closed_forms.cpp) ----
class DoublePendulum:
    def __init__(self, m1, m2, l1, l2, k1, k2, b1, b2):
        self.m1, self.m2, self.l1, self.l2 = m1, m2, l1, l2
        self.k1, self.k2, self.b1, self.b2 = k1, k2, b1, b2

    def model(self):
        return whip.Model.from_parameters(2, length=[self.l1, self.l2], mass=[self.m1, self.m2],
                                          stiffness=[self.k1, self.k2], damping=[self.b1, self.b2])

    def qdd(self, q, qd, tau):
        m1, m2, l1, l2 = self.m1, self.m2, self.l1, self.l2
        th1, th2 = q[0], q[0] + q[1]
        th1d, th2d = qd[0], qd[0] + qd[1]
        c12, s12 = math.cos(th1 - th2), math.sin(th1 - th2)
        Qq1, Qq2 = tau[0] - self.b1 * qd[0], tau[1] - self.b2 * qd[1]
        Q1, Q2 = Qq1 - Qq2, Qq2
        A = np.array([[(m1 + m2) * l1 ** 2, m2 * l1 * l2 * c12], [m2 * l1 * l2 * c12, m2 * l2 ** 2]])
        rhs = np.array([
            -m2 * l1 * l2 * s12 * th2d ** 2 - (m1 + m2) * G * l1 * math.sin(th1) - self.k1 * th1 + self.k2 * (th2 - th1) + Q1,
            m2 * l1 * l2 * s12 * th1d ** 2 - m2 * G * l2 * math.sin(th2) - self.k2 * (th2 - th1) + Q2,
        ])
        thdd = np.linalg.solve(A, rhs)
        return np.array([thdd[0], thdd[1] - thdd[0]])

    def tip(self, q):
        th1, th2 = q[0], q[0] + q[1]
        return np.array([self.l1 * math.sin(th1) + self.l2 * math.sin(th2), 0.0,
                         -self.l1 * math.cos(th1) - self.l2 * math.cos(th2)])

    def energy(self, q, qd):
        m1, m2, l1, l2 = self.m1, self.m2, self.l1, self.l2
        th1, th2 = q[0], q[0] + q[1]
        th1d, th2d = qd[0], qd[0] + qd[1]
        T = 0.5 * (m1 + m2) * l1 ** 2 * th1d ** 2 + 0.5 * m2 * l2 ** 2 * th2d ** 2 \
            + m2 * l1 * l2 * math.cos(th1 - th2) * th1d * th2d
        V = -(m1 + m2) * G * l1 * math.cos(th1) - m2 * G * l2 * math.cos(th2)
        S = 0.5 * self.k1 * q[0] ** 2 + 0.5 * self.k2 * q[1] ** 2
        return T, V, S


PENDULUM = DoublePendulum(0.7, 0.4, 0.5, 0.3, 0.2, 0.1, 0.03, 0.02)
STATES = [(np.array([0.3, -0.8]), np.array([1.1, -0.4]), np.array([0.2, -0.1])),
          (np.array([-1.2, 2.0]), np.array([-2.5, 3.0]), np.array([0.0, 0.0])),
          (np.array([2.9, 0.4]), np.array([0.0, 0.7]), np.array([-0.5, 0.3]))]


@pytest.mark.parametrize("q, qd, tau", STATES)
def test_forward_matches_the_double_pendulum_closed_form(q, qd, tau):
    qdd = whip.forward(PENDULUM.model(), q, qd, tau)
    np.testing.assert_allclose(qdd, PENDULUM.qdd(q, qd, tau), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("q, qd, tau", STATES)
def test_energy_and_tip_match_the_double_pendulum_closed_form(q, qd, tau):
    model = PENDULUM.model()
    T, V, S = PENDULUM.energy(q, qd)
    e = whip.energy(model, q, qd)
    assert e["kinetic"] == pytest.approx(T, rel=1e-13, abs=1e-14)
    assert e["gravity"] == pytest.approx(V, rel=1e-13, abs=1e-14)
    assert e["spring"] == pytest.approx(S, rel=1e-13, abs=1e-14)
    assert e["total"] == pytest.approx(T + V + S, rel=1e-13, abs=1e-14)
    np.testing.assert_allclose(whip.tip_position(model, q), PENDULUM.tip(q), atol=1e-14)


def test_double_pendulum_modes_match_the_closed_form():
    # Undamped, k = 0, l1 = l2 = l, m1 = m2: omega^2 = (2 -+ sqrt 2) g / l (tests/test_linear_modes.cpp).
    l = 0.4
    model = whip.Model.from_parameters(2, length=l, mass=0.3)
    modes = whip.modes(model)
    assert modes["undamped"]
    expected = np.sqrt((2 - np.array([1, -1]) * math.sqrt(2)) * G / l) / (2 * math.pi)
    np.testing.assert_allclose(modes["frequency_hz"], expected, rtol=1e-10)
    assert modes["shapes"].shape == (2, 2)


@pytest.mark.parametrize("preset, arm", [("fitted", "planar"), ("short", "spatial"), ("medium", "none")])
def test_forward_matches_the_cli(preset, arm):
    model = whip.Model.preset(preset, arm=arm)
    rng = np.random.default_rng(20)
    q, qd, tau = (rng.uniform(-1, 1, model.nv) for _ in range(3))
    qdd = whip.forward(model, q, qd, tau)
    ref = cli("forward", "--whip", preset, "--arm", arm, f"--q={csv_list(q)}", f"--qd={csv_list(qd)}",
              f"--tau={csv_list(tau)}", "--json")
    assert ref["dof"] == model.nv and ref["joints"] == model.joint_names
    np.testing.assert_allclose(qdd, ref["qdd"], rtol=1e-13, atol=1e-9)


def test_inverse_and_mass_matrix_are_consistent_with_forward():
    model = whip.Model.preset("fitted", arm="planar")
    rng = np.random.default_rng(3)
    q, qd, tau = (rng.uniform(-1, 1, model.nv) for _ in range(3))
    qdd = whip.forward(model, q, qd, tau)
    np.testing.assert_allclose(whip.inverse(model, q, qd, qdd), tau, atol=1e-9)
    M = whip.mass_matrix(model, q)
    assert M.shape == (model.nv, model.nv)
    np.testing.assert_allclose(M, M.T, atol=1e-15)
    bias = whip.inverse(model, q, qd, np.zeros(model.nv))
    np.testing.assert_allclose(M @ qdd + bias, tau, atol=1e-9)


def test_models_from_a_file_and_parameters():
    m = whip.Model.from_parameters(3, length=[0.1, 0.2, 0.3], mass=0.05, stiffness=0.1, damping=0.01, arm="planar")
    assert (m.nv, m.arm_dof, m.whip_nodes, m.arm) == (5, 2, 3, "planar")
    assert m.whip_length == pytest.approx(0.6)
    s = whip.Model.preset("short", spatial=True)
    assert s.spatial and s.nv == 20
    assert "fitted" in whip.presets()


def test_model_file(tmp_path):
    f = tmp_path / "m.json"
    f.write_text(json.dumps({"whip": {"nodes": 4, "length": 0.2, "mass": [0.1, 0.1, 0.05, 0.05],
                                      "stiffness": 0.3, "damping": 0.01}, "arm": "none"}))
    m = whip.Model.from_file(str(f))
    assert m.nv == 4 and m.whip_mass == pytest.approx(0.3)


def test_direction_nodes_have_nq_quaternion_numbers_and_move_as_hinge2():
    # Issue 15: a direction node's q is a unit quaternion (w, x, y, z), so nq = nv + 2 per node.
    d = whip.Model.from_parameters(5, length=0.1, mass=0.1, node_radius=0.0, node_joint="direction")
    h = whip.Model.from_parameters(5, length=0.1, mass=0.1, node_radius=0.0, spatial=True)
    assert d.node_joint == "direction" and d.spatial and h.node_joint == "hinge2"
    assert (d.nv, d.nq, h.nq) == (10, 20, 10)
    assert d.configuration_names[:4] == ["quat1_w", "quat1_x", "quat1_y", "quat1_z"]
    np.testing.assert_array_equal(d.neutral(), np.tile([1.0, 0.0, 0.0, 0.0], 5))
    # The planar release at 0.4 rad: node 1 turned by 0.4 about -y, and hinge2's (0, -1, 0) hinge at 0.4.
    qd = d.neutral()
    qd[:4] = [np.cos(0.2), 0.0, -np.sin(0.2), 0.0]
    qh = np.zeros(h.nq)
    qh[1] = 0.4
    a = whip.simulate(d, qd, duration=0.5, sample_rate=20, integrator="rk4", dt=1e-5)
    b = whip.simulate(h, qh, duration=0.5, sample_rate=20, integrator="rk4", dt=1e-5)
    assert a["q"].shape == (11, 20) and a["qd"].shape == (11, 10)
    np.testing.assert_allclose(np.linalg.norm(a["q"].reshape(11, 5, 4), axis=2), 1.0, atol=1e-12)
    np.testing.assert_allclose(a["tip"], b["tip"], atol=1e-9)
    np.testing.assert_allclose(whip.tip_position(d, a["q"][-1]), a["tip"][-1], atol=1e-14)
    with pytest.raises(ValueError, match="unit quaternion"):
        whip.simulate(d, np.zeros(d.nq), duration=0.1)
    with pytest.raises(ValueError, match="expected nq = 20"):
        whip.simulate(d, np.zeros(d.nv), duration=0.1)


def test_simulate_returns_arrays_consistent_with_the_model():
    model = PENDULUM.model()
    q0 = np.array([0.5, -0.2])
    r = whip.simulate(model, q0, duration=1.0, sample_rate=50, integrator="rk4", dt=1e-4)
    n = len(r["t"])
    assert n == 51 and r["t"][0] == 0.0 and r["t"][-1] == pytest.approx(1.0)
    assert r["q"].shape == (n, 2) and r["qd"].shape == (n, 2)
    assert r["energies"].shape == (n, 4) and r["tip"].shape == (n, 3)
    np.testing.assert_allclose(r["q"][0], q0)
    for row in (0, n // 2, n - 1):
        np.testing.assert_allclose(r["tip"][row], PENDULUM.tip(r["q"][row]), atol=1e-12)
        T, V, S = PENDULUM.energy(r["q"][row], r["qd"][row])
        np.testing.assert_allclose(r["energies"][row], [T, V, S, T + V + S], rtol=1e-10, atol=1e-12)
    # Damped: the total energy only falls.
    assert np.all(np.diff(r["energies"][:, 3]) < 1e-9)


def test_simulate_matches_the_cli(tmp_path):
    model = whip.Model.preset("short")
    q0 = np.full(model.nv, 0.05)
    r = whip.simulate(model, q0, duration=0.5, sample_rate=10)
    ref = cli("simulate", "--whip", "short", f"--q={csv_list(q0)}", "--duration", "0.5", "--sample-rate", "10",
              "--json")
    assert ref["samples"] == len(r["t"]) and ref["steps"] == r["steps"]
    np.testing.assert_allclose(r["energies"][[0, -1], 3], [ref["E0"], ref["E_end"]], rtol=1e-14)
    np.testing.assert_allclose(r["tip"][-1], ref["tip_end"], atol=1e-14)


def test_simulate_releases_the_gil():
    # With a 1 s switch interval no thread hands the GIL over within the 0.1 s
    # simulation unless the call releases it: the main thread's counter then
    # moves only while the worker is inside the C++ call if it was released.
    import sys
    model = whip.Model.preset("fitted")
    q0 = np.full(model.nv, 0.1)
    counter, during, done = [0], [], []

    def work():
        before = counter[0]
        done.append(whip.simulate(model, q0, duration=3.0))
        during.append(counter[0] - before)

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        while worker.is_alive():
            counter[0] += 1
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert done and len(done[0]["t"]) == 301
    assert during[0] > 1000


def test_evaluate_at_the_fitted_thesis_optimum():
    task = whip.Task("planar")
    assert task.parameter_names == ["phi_1i", "phi_2i", "phi_1f", "phi_2f", "D"]
    optimum = whip.thesis_optimum("planar", "fitted")
    np.testing.assert_allclose(optimum["params"], [-1.367, 0.015, 1.571, 0.054, 0.810])
    e = task.evaluate(optimum["params"])
    assert e["ok"]
    # MuJoCo 2.2.2 gives 0.01521616873719956 for the same movement (tests/golden/crosscheck_planar_fitted.json).
    assert e["L_star"] == pytest.approx(0.015216168737, abs=1e-11)
    assert e["L_star_continuous"] <= e["L_star"]


@pytest.mark.parametrize("target, L_mujoco", [(1, 0.049918), (3, 0.135904)])
def test_evaluate_the_spatial_thesis_optima(target, L_mujoco):
    # Table 8.2's movements on the 54-DOF spatial task; MuJoCo 2.2.2's L* (docs/mujoco-crosscheck.md).
    task = whip.Task("spatial", target_index=target)
    assert len(task.parameter_names) == 9
    e = task.evaluate(whip.thesis_optimum("spatial", "fitted", target)["params"])
    assert e["ok"] and e["L_star"] == pytest.approx(L_mujoco, abs=1e-6)


def test_landscape_slice_agrees_with_evaluate():
    task = whip.Task("planar", model=whip.Model.preset("short", arm="planar"), duration=1.5)
    centre = whip.thesis_optimum("planar", "short")["params"]
    r = task.landscape("phi_1f", "D", centre, half_width=0.02, step=0.01, threads=2)
    assert r["L"].shape == (len(r["a"]), len(r["b"])) == (5, 5) and r["failed"] == 0
    i, j = 1, 3
    p = np.array(centre, dtype=float)
    p[2], p[4] = r["a"][i], r["b"][j]
    assert r["L"][i, j] == pytest.approx(task.evaluate(p)["L_star"], abs=1e-15)
    assert r["L_min"] == pytest.approx(r["L"].min(), abs=1e-15)


def test_optimize_reports_progress():
    task = whip.Task("planar", model=whip.Model.preset("short", arm="planar"), duration=1.5)
    seen = []
    r = task.optimize(evaluations=12, progress=lambda i, best: seen.append((i, best)))
    assert [i for i, _ in seen] == list(range(1, r["evaluations"] + 1))
    bests = [b for _, b in seen]
    assert all(b2 <= b1 for b1, b2 in zip(bests, bests[1:]))
    assert r["L_star"] == pytest.approx(bests[-1])
    assert r["best"]["L_star"] == pytest.approx(r["L_star"], abs=1e-15)
    assert np.all(r["params"] >= task.lower) and np.all(r["params"] <= task.upper)


def test_optimize_with_a_batch_algorithm_is_the_same_on_1_and_2_threads():
    task = whip.Task("planar", model=whip.Model.preset("short", arm="planar"), duration=0.8)
    runs = [task.optimize(evaluations=14, algorithm="cmaes", seed=5, population=6, threads=n) for n in (1, 2)]
    assert [r["threads"] for r in runs] == [1, 2]
    assert runs[0]["evaluations"] == runs[1]["evaluations"] == 14
    assert runs[0]["L_star"] == runs[1]["L_star"]
    assert np.array_equal(runs[0]["params"], runs[1]["params"])
    with pytest.raises(ValueError, match="threads 2 with algorithm 'direct-l'"):
        task.optimize(evaluations=3, threads=2)


def test_an_exception_in_the_progress_callback_is_raised():
    task = whip.Task("planar", model=whip.Model.preset("short", arm="planar"), duration=1.0)

    def progress(i, best):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        task.optimize(evaluations=3, progress=progress)


def test_energy_study_release_reproduces_the_drift_signs():
    runs = whip.energy_study("release", [1, 5], duration=20.0)
    assert [r["nodes"] for r in runs] == [1, 5] and all(r["ok"] for r in runs)
    # docs/energy-study.md: N = 1 stays bounded, N = 5 drifts upward (figure 4-4).
    one, five = runs
    assert abs(one["trend_rel"]) < 5 * one["trend_stderr_rel"] + 1e-9
    assert five["trend_rel"] > 10 * five["trend_stderr_rel"]


def test_identify_recovers_table_6_1_and_its_own_modes():
    (fit,) = whip.identify(0.45, 29.24, [25], total_length=1.8, total_mass=0.3)
    assert fit["converged"] and fit["nodes"] == 25
    # Table 6.1: k = 0.242 N m/rad, b = 0.092 N m s/rad.
    assert fit["stiffness"] == pytest.approx(0.242, abs=5e-4)
    assert fit["damping"] == pytest.approx(0.092, abs=5e-4)
    # The whip built from the fit has that lowest mode (the engine's linearisation, not the fit's matrices).
    model = whip.Model.from_parameters(25, length=1.8 / 25, mass=0.3 / 25, stiffness=fit["stiffness"],
                                       damping=fit["damping"])
    modes = whip.modes(model)
    lowest = int(np.argmax(modes["decay_time_s"]))
    assert modes["frequency_hz"][lowest] == pytest.approx(0.45, rel=1e-6)
    assert modes["decay_time_s"][lowest] == pytest.approx(29.24, rel=1e-6)


def test_spectrum_study_finds_the_lowest_mode():
    # README: N = 3, (l, m, k, b) = (0.1, 0.02, 0.05, 0.001): refined peak 1.16822 Hz, theory 1.16823 Hz.
    model = whip.Model.from_parameters(3, length=0.1, mass=0.02, stiffness=0.05, damping=0.001)
    (run,) = whip.spectrum_study(model)
    assert run["damping"] == pytest.approx(0.001)
    assert run["dominant"]["frequency_hz"] == pytest.approx(1.16822, abs=2e-5)
    lowest = whip.modes(model)["frequency_hz"][0]
    assert run["theory_hz"][0] == pytest.approx(lowest, rel=1e-9)
    assert run["dominant"]["frequency_hz"] == pytest.approx(lowest, abs=1e-4)
    k = int(np.argmax(run["magnitude"]))
    assert run["frequency_hz"][k] == pytest.approx(run["dominant"]["bin_frequency_hz"], abs=1e-12)
    two = whip.spectrum_study(model, [0.0, 0.0005], duration=70.0)
    assert [r["damping"] for r in two] == [0.0, 0.0005]


def test_work_precision_study_orders():
    r = whip.work_precision_study(nodes=3, duration=0.5, labels=["semi-implicit-euler", "rk4"], dts=[1e-3, 1e-4],
                                  reference_dt=5e-5, repeats=1)
    assert len(r["runs"]) == 4 and r["discrepancy"] < 1e-9
    euler_coarse, euler_fine, rk4_coarse, _ = r["runs"]
    assert euler_coarse["label"] == "semi-implicit-euler" and euler_coarse["dt"] == 1e-3
    # First order: a tenth of the step, about a tenth of the error; RK4 far below.
    assert euler_coarse["tip_error"] / euler_fine["tip_error"] == pytest.approx(10.0, rel=0.3)
    assert rk4_coarse["tip_error"] < 1e-3 * euler_coarse["tip_error"]
    assert r["baseline"] == 1 and r["cheapest"][0] == -1 and r["cheapest"][1] in (2, 3)


def test_decay_study_fits_the_lowest_mode():
    # Figure 6-5 (README: f = 0.44986 Hz, tau = 29.49 s over 20 s, against the linear 0.45001 Hz, 29.17 s).
    d = whip.decay_study(duration=20.0)
    assert d["converged"] and d["tip_offset"] == pytest.approx(0.2, rel=1e-12)
    assert len(d["t"]) == len(d["tip_x"]) == 10001
    assert d["tip_x"][0] == pytest.approx(0.2, rel=1e-12)
    assert d["fit"]["frequency_hz"] == pytest.approx(0.44986, abs=5e-5)
    assert d["fit"]["decay_time_s"] == pytest.approx(29.49, abs=0.05)
    fitted = whip.modes(whip.Model.preset("fitted"))
    lowest = int(np.argmax(fitted["decay_time_s"]))
    assert d["linear_frequency_hz"] == pytest.approx(fitted["frequency_hz"][lowest], rel=1e-9)
    # The fitted curve follows the record (eq. 6.1: x = C e^(-t/tau) sin(2 pi f t + phi)).
    f = d["fit"]
    model_x = f["amplitude"] * np.exp(-f["decay_rate"] * d["t"]) * np.sin(2 * np.pi * f["frequency_hz"] * d["t"] + f["phase"])
    assert np.sqrt(np.mean((model_x - d["tip_x"]) ** 2)) == pytest.approx(d["rms_residual"], rel=1e-6)


@pytest.mark.parametrize("call, quantity", [
    (lambda: whip.forward(PENDULUM.model(), np.zeros(3), np.zeros(2)), "q has size 3"),
    (lambda: whip.inverse(PENDULUM.model(), np.zeros(2), np.zeros(2), np.zeros(5)), "qdd has size 5"),
    (lambda: whip.tip_position(PENDULUM.model(), np.zeros(1)), "q has size 1"),
    (lambda: whip.Model.from_parameters(0, length=0.1, mass=0.1), "nodes 0"),
    (lambda: whip.Model.from_parameters(2, length=[0.1], mass=0.1), "length has 1 values"),
    (lambda: whip.Model.preset("nope"), "nope"),
    (lambda: whip.simulate(PENDULUM.model(), duration=-1.0), "duration -1"),
    (lambda: whip.simulate(PENDULUM.model(), duration=1.0, integrator="euler"), "integrator 'euler'"),
    (lambda: whip.simulate(PENDULUM.model(), duration=1.0, dt=0.0), "dt = 0"),
    (lambda: whip.Task("planar", duration=0.0), "duration 0"),
    (lambda: whip.Task("sideways"), "task 'sideways'"),
    (lambda: whip.Task("planar").evaluate(np.zeros(3)), "3 parameters given"),
    (lambda: whip.energy_study("release", [0], duration=1.0), "node count 0"),
])
def test_bad_arguments_raise_value_error_naming_the_quantity(call, quantity):
    with pytest.raises(ValueError, match=quantity.replace("(", r"\(")):
        call()


def test_a_diverging_simulation_raises_numerical_error():
    model = whip.Model.preset("fitted")
    with pytest.raises(whip.NumericalError, match=r"at t = .* s: .* at joint 'node"):
        whip.simulate(model, np.full(model.nv, 0.5), duration=2.0, integrator="rk4", dt=0.01)
    assert issubclass(whip.NumericalError, RuntimeError)


def test_ball_shoulder_is_a_quaternion_and_runs_the_spatial_task():
    # Issue 37: the spatial arm's shoulder as one ball joint: its q is a unit quaternion, nq = nv + 1.
    m = whip.Model.preset("fitted", arm="spatial", shoulder="ball")
    a = whip.Model.preset("fitted", arm="spatial")
    assert (m.shoulder, a.shoulder) == ("ball", "angles")
    assert (m.nv, m.nq, a.nq) == (54, 55, 54)
    assert m.configuration_names[:4] == ["ball1_w", "ball1_x", "ball1_y", "ball1_z"]
    task = whip.Task("spatial", model=m, target_index=1, duration=1.5)
    e = task.evaluate(whip.thesis_optimum("spatial", "fitted", 1)["params"])
    assert e["ok"] and 0.01 < e["L_star"] < 3.0
    with pytest.raises(ValueError, match="shoulder = ball with arm = planar"):
        whip.Model.preset("fitted", arm="planar", shoulder="ball")
