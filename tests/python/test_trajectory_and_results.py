"""Task.evaluate(params, trajectory=True) against `whip evaluate --out`'s
CSV, and the result objects (whip.Result: mappings with a repr)."""
import collections.abc
import json
import os
import subprocess

import numpy as np
import pytest

import whip

WHIP_EXE = os.environ.get("WHIP_EXE", "whip")


def csv_field(name, value):
    """A number as the trajectory CSV writes it (apps/studies/task_study.cpp)."""
    if name == "t":
        return f"{value:.6f}"
    if name.startswith(("tip_v", "q_", "quat")):
        return f"{value:.17g}"
    return f"{value:.12g}"


@pytest.mark.parametrize("kind, extra", [("planar", []), ("spatial", ["--duration", "1.0"])])
def test_trajectory_arrays_equal_the_csv(tmp_path, kind, extra):
    params = whip.thesis_optimum(kind, "fitted")["params"]
    out = tmp_path / "trajectory.csv"
    ref = json.loads(subprocess.run([WHIP_EXE, "evaluate", "--task", kind, *extra,
                                     "--params=" + ",".join(f"{x:.17g}" for x in params),
                                     "--out", str(out), "--sample-rate", "50", "--json"],
                                    check=True, capture_output=True, text=True).stdout)
    task = whip.Task(kind, duration=1.0 if extra else 3.0)
    e = task.evaluate(params, trajectory=True, trajectory_rate=50)
    assert e["L_star"] == ref["L_star"] and e["t_star"] == ref["t_star"]
    # The same task: the library's settings text, hashed, as the CLI's provenance gives it.
    assert e["provenance"]["settings_hash"] == ref["provenance"]["settings_hash"]
    assert e.provenance.version == ref["provenance"]["version"] == whip.__version__
    lines = [line.rstrip("\n") for line in open(out) if not line.startswith("#")]
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    tr = e["trajectory"]
    assert list(tr.keys()) == header
    assert all(len(tr[c]) == len(rows) for c in header) and len(rows) == round(task.duration * 50) + 1
    for c, name in enumerate(header):
        assert [csv_field(name, v) for v in tr[name]] == [row[c] for row in rows], name
    np.testing.assert_allclose(np.column_stack([tr["tip_x"], tr["tip_y"], tr["tip_z"]]),
                               [whip.tip_position(task.model, q) for q in
                                np.column_stack([tr[f"q_{i + 1}"] for i in range(task.model.nq)])], atol=1e-14)


def test_results_are_mappings_with_a_repr():
    task = whip.Task("planar", duration=1.0)
    e = task.evaluate(whip.thesis_optimum("planar", "fitted")["params"])
    assert isinstance(e, collections.abc.Mapping) and not isinstance(e, dict)
    assert e.kind == "TaskEvaluation" and e.L_star == e["L_star"] and "L_star" in e and len(e) == len(list(e))
    assert dict(e)["steps"] == e.steps == 10000 and e.get("absent", 3) == 3
    text = repr(e)
    # The keys in the library's JSON order (alphabetical, issue 32), each as key=value.
    assert text.startswith("TaskEvaluation(L_star=") and ", ok=True, " in text and f"L_star={e.L_star!r}" in text
    with pytest.raises(AttributeError, match="has no 'L_sta'"):
        e.L_sta
    with pytest.raises(KeyError):
        e["L_sta"]
    r = whip.simulate(whip.Model.preset("short"), duration=0.1)
    assert "q=array(shape=(11, 10))" in repr(r) and r.kind == "Simulation"
    assert repr(task).startswith("<whip.Task planar (single movement, 5 parameters), T = 1 s, t0 = 0.1 s")
    assert whip.Simulator.__module__ == "whip" and whip.NumericalError.__module__ == "whip"
