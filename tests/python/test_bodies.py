"""Bodies and Jacobians (apps/python/bodies.cpp): positions against
tip_position and the double pendulum's closed form, velocities against J qd
and finite differences in time, Jacobians against finite differences in q."""
import collections.abc
import math

import numpy as np
import pytest

import whip

MODELS = [("fitted", "planar"), ("short", "spatial"), ("medium", "none")]


def random_state(model, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, model.nq), rng.uniform(-2, 2, model.nv)


@pytest.mark.parametrize("preset, arm", MODELS)
def test_body_positions_match_tip_position(preset, arm):
    model = whip.Model.preset(preset, arm=arm)
    q, qd = random_state(model, 1)
    b = whip.bodies(model, q, qd)
    assert b["position"].shape == b["com"].shape == (model.nv, 3) and b["rotation"].shape == (model.nv, 3, 3)
    assert b["names"] == model.body_names == model.joint_names
    tip = whip.tip_position(model, q)
    R, p = b["rotation"][model.tip_body], b["position"][model.tip_body]
    np.testing.assert_allclose(p + R @ model.tip_offset, tip, rtol=0, atol=1e-14)
    np.testing.assert_allclose(whip.point_position(model, q, model.tip_body, model.tip_offset), tip, rtol=0, atol=1e-14)
    # The last node's mass is the tip (the trajectory CSV's node N and tip columns).
    np.testing.assert_allclose(b["com"][model.node_bodies[-1]], tip, rtol=0, atol=1e-14)
    # Each child's origin is its joint's origin on the parent: the chain is connected.
    for i, parent in enumerate(model.parent):
        if parent >= 0:
            d = b["position"][i] - b["position"][parent]
            assert np.linalg.norm(d) <= 1.0
    np.testing.assert_allclose(np.einsum("nij,nkj->nik", b["rotation"], b["rotation"]),
                               np.broadcast_to(np.eye(3), (model.nv, 3, 3)), atol=1e-13)


def test_body_positions_match_the_double_pendulum_closed_form():
    l1, l2 = 0.5, 0.3
    model = whip.Model.from_parameters(2, length=[l1, l2], mass=[0.7, 0.4])
    q = np.array([0.3, -0.8])
    th1, th2 = q[0], q[0] + q[1]
    b = whip.bodies(model, q)
    np.testing.assert_allclose(b["com"][0], [l1 * math.sin(th1), 0, -l1 * math.cos(th1)], atol=1e-15)
    np.testing.assert_allclose(b["com"][1], b["com"][0] + [l2 * math.sin(th2), 0, -l2 * math.cos(th2)], atol=1e-15)
    np.testing.assert_allclose(b["position"][0], [0, 0, 0], atol=1e-15)


@pytest.mark.parametrize("preset, arm", MODELS)
def test_jacobians_match_finite_differences(preset, arm):
    model = whip.Model.preset(preset, arm=arm)
    q, _ = random_state(model, 2)
    eps = 1e-6
    for body in (model.tip_body, model.nv // 2, 0):
        local = np.array([0.01, -0.02, 0.03]) if body != model.tip_body else model.tip_offset
        J = whip.point_jacobian(model, q, body, local)
        assert J.shape == (3, model.nv)
        fd = np.empty_like(J)
        for j in range(model.nv):
            dq = np.zeros(model.nq)
            dq[j] = eps
            fd[:, j] = (whip.point_position(model, q + dq, body, local)
                        - whip.point_position(model, q - dq, body, local)) / (2 * eps)
        np.testing.assert_allclose(J, fd, rtol=0, atol=1e-8)
        np.testing.assert_array_equal(J[:, body + 1:], 0.0)  # joints after the body (children come later)


@pytest.mark.parametrize("preset, arm", MODELS)
def test_body_velocities_match_jacobians_and_finite_differences(preset, arm):
    model = whip.Model.preset(preset, arm=arm)
    q, qd = random_state(model, 3)
    b = whip.bodies(model, q, qd)
    eps = 1e-6
    ahead, behind = whip.bodies(model, q + eps * qd), whip.bodies(model, q - eps * qd)
    for i in range(model.nv):
        J = whip.point_jacobian(model, q, i, model.body_com[i])
        np.testing.assert_allclose(b["com_velocity"][i], J @ qd, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b["velocity"][i], whip.point_jacobian(model, q, i) @ qd, rtol=0, atol=1e-12)
        np.testing.assert_allclose(b["com_velocity"][i], (ahead["com"][i] - behind["com"][i]) / (2 * eps),
                                   rtol=0, atol=1e-7)
        # The rotation's rate: dR/dt = [omega]x R.
        dR = (ahead["rotation"][i] - behind["rotation"][i]) / (2 * eps)
        W = dR @ b["rotation"][i].T
        np.testing.assert_allclose([W[2, 1], W[0, 2], W[1, 0]], b["angular_velocity"][i], rtol=0, atol=1e-7)


def test_bodies_by_name_and_bad_input():
    model = whip.Model.preset("short", arm="planar")
    q = np.zeros(model.nq)
    name = model.body_names[3]
    np.testing.assert_array_equal(whip.point_position(model, q, name), whip.point_position(model, q, 3))
    np.testing.assert_array_equal(whip.point_position(model, q, -1), whip.point_position(model, q, model.nv - 1))
    with pytest.raises(ValueError, match="no body of that name"):
        whip.point_jacobian(model, q, "elbow-ish")
    with pytest.raises(ValueError, match="expected an index"):
        whip.point_jacobian(model, q, model.nv)
    with pytest.raises(ValueError, match="q has size 2: expected nq"):
        whip.bodies(model, np.zeros(2))
    assert isinstance(whip.bodies(model, q), collections.abc.Mapping)
