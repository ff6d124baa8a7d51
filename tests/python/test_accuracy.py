"""Task(accuracy=...) (issue 34): the converged task through Python."""
import pytest

import whip


def test_converged_task_agrees_with_a_fine_rk4_run():
    params = whip.thesis_optimum("planar", "short")["params"]
    short = whip.Model.preset("short", arm="planar")
    converged = whip.Task("planar", model=short, accuracy="converged")
    assert converged.accuracy == "converged" and converged.integrator == "rk4"
    assert converged.dt == pytest.approx(5e-4)  # the short whip's dampers are not stiff
    fine = whip.Task("planar", model=short, integrator="rk4", dt=2e-5).evaluate(params)
    c = converged.evaluate(params)
    assert c.ok and c.L_star == c.L_star_continuous
    assert abs(c.L_star - fine.L_star_continuous) < 5e-5  # 0.05 mm
    thesis = whip.Task("planar", model=short)
    assert thesis.accuracy == "thesis" and thesis.integrator == "semi-implicit-euler"


def test_the_fitted_whip_gets_the_implicit_dampers():
    # RK4's real stability bound 2.785 / lambda_max(M^-1 B), lambda_max = 23,479 1/s: h <= 1.19e-4 < 5e-4, so the
    # converged task steps the fitted whip with the IMEX scheme (dampers implicit) at 5e-4.
    task = whip.Task("planar", accuracy="converged")
    assert task.integrator == "imex" and task.dt == pytest.approx(5e-4)
    params = whip.thesis_optimum("planar", "fitted")["params"]
    fine = whip.Task("planar", integrator="rk4", dt=2e-5).evaluate(params)
    assert abs(task.evaluate(params).L_star - fine.L_star_continuous) < 5e-5


def test_bad_accuracy_is_a_value_error():
    with pytest.raises(ValueError, match="accuracy 'exact' is unknown"):
        whip.Task("planar", accuracy="exact")
    with pytest.raises(ValueError, match="chooses its own integrator"):
        whip.Task("planar", accuracy="converged", integrator="cvode")


def test_robust_optimize_minimises_the_mean_over_the_draws():
    # Issue 34, item 4: Task.optimize(robust=...) minimises the mean L* over motor-noise draws (the same draws for
    # every candidate); L_star stays the nominal movement's, and the statistic is the mean of its draws.
    task = whip.Task("planar", model=whip.Model.preset("short", arm="planar"), duration=0.8)
    r = task.optimize(evaluations=5, robust={"statistic": "mean", "draws": 3}, threads=2)
    rb = r["robust"]
    assert rb["statistic"] == "mean" and len(rb["draws"]) == 3 and rb["failed"] == 0
    assert rb["value"] == pytest.approx(sum(rb["draws"]) / 3, abs=1e-15)
    assert r["L_star"] == pytest.approx(task.evaluate(r["params"])["L_star"], abs=1e-15)
    assert r["L_star"] != rb["value"]
    worst = task.optimize(evaluations=5, robust={"statistic": "worst", "draws": 3})
    assert worst["robust"]["value"] == max(worst["robust"]["draws"])
    with pytest.raises(ValueError, match="robust key 'sigma'"):
        task.optimize(evaluations=5, robust={"sigma": 0.01})
    with pytest.raises(ValueError, match="robust draws 0"):
        task.optimize(evaluations=5, robust={"draws": 0})
