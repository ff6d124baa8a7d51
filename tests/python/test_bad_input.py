"""Bad input in Python (issue 33, item 5): a ValueError naming the argument, never a NaN array or a result."""
import math

import numpy as np
import pytest

import whip


@pytest.fixture(scope="module")
def model():
    return whip.Model.preset("short")


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan, 1e308])
def test_forward_refuses_non_finite_or_huge_state(model, bad):
    q, qd = np.zeros(model.nv), np.zeros(model.nv)
    qd_bad = qd.copy()
    qd_bad[0] = bad
    with pytest.raises(ValueError, match="qd holds .* at entry 1: expected finite numbers"):
        whip.forward(model, q, qd_bad)
    q_bad = q.copy()
    q_bad[2] = bad
    with pytest.raises(ValueError, match="q holds .* at entry 3"):
        whip.forward(model, q_bad, qd)
    with pytest.raises(ValueError, match="tau holds"):
        whip.forward(model, q, qd, qd_bad)


def test_other_passes_refuse_nan(model):
    q = np.full(model.nv, math.nan)
    z = np.zeros(model.nv)
    for call in (lambda: whip.mass_matrix(model, q), lambda: whip.energy(model, q, z),
                 lambda: whip.tip_position(model, q), lambda: whip.inverse(model, z, z, q)):
        with pytest.raises(ValueError, match="holds nan at entry 1"):
            call()
    assert np.isfinite(whip.forward(model, z, z)).all()  # a good state still works


def test_zero_quaternion_is_refused():
    m = whip.Model.preset("short", node_joint="direction")
    q = np.zeros(m.nq)
    with pytest.raises(ValueError, match="expected a unit quaternion"):
        whip.tip_position(m, q)


def test_nan_start_point_and_empty_node_counts():
    task = whip.Task("planar")
    x0 = [math.nan] * len(task.parameter_names) if hasattr(task, "parameter_names") else [math.nan] * 5
    with pytest.raises(ValueError, match="start point: .* = nan lies outside its bounds"):
        task.optimize(algorithm="bobyqa", evaluations=3, x0=x0)
    with pytest.raises(ValueError, match="node_counts is empty"):
        whip.identify(0.45, 29.0, node_counts=[], total_length=1.8, total_mass=0.3)
