"""Model.from_file: the library's one model loader (core/io/model_file.hpp), JSON or MJCF by content.

Independent evidence: the C++ CLI's `whip evaluate --model FILE`, which calls the same
loader, and the thesis's short-whip optimum (table 7.2) on the authors' own N10 file.
"""
import json
import os
import shutil
import subprocess

import pytest

import whip

WHIP_EXE = os.environ.get("WHIP_EXE", "whip")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")
N10 = os.path.join(DATA, "1_2D_model_w_N10.xml")
SHORT_OPTIMUM = [-1.312, 1.670, 1.565, 0.000, 0.667]  # table 7.2, the short whip


def cli_json(*args):
    out = subprocess.run([WHIP_EXE, *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_mjcf_file_evaluates_as_the_cli_does():
    with pytest.warns(UserWarning, match="contacts dropped"):
        model = whip.Model.from_file(N10)
    task = whip.Task("planar", model=model)
    r = task.evaluate(SHORT_OPTIMUM)
    c = cli_json("evaluate", "--task", "planar", "--model", N10,
                 "--params=" + ",".join(f"{x:.3f}" for x in SHORT_OPTIMUM), "--json")
    assert r["ok"] and c["L_star"] > 0.0
    assert abs(r["L_star"] - c["L_star"]) <= 1e-12
    assert abs(r["t_star"] - c["t_star"]) <= 1e-12


def test_format_is_read_from_the_content_not_the_name(tmp_path):
    renamed = tmp_path / "model.json"  # MJCF under a JSON name
    shutil.copy(N10, renamed)
    with pytest.warns(UserWarning):
        a = whip.Model.from_file(str(renamed))
    with pytest.warns(UserWarning):
        b = whip.Model.from_file(N10)
    assert a.nv == b.nv == 12
    j = tmp_path / "whip.xml"  # JSON under an MJCF name
    j.write_text('  {"whip": {"nodes": 3, "length": 0.1, "mass": 0.1}}\n')
    assert whip.Model.from_file(str(j)).nv == 3


def test_strict_and_arm_joints(tmp_path):
    with pytest.raises(ValueError, match="contacts dropped"):
        whip.Model.from_file(N10, strict=True)
    with pytest.warns(UserWarning):
        assert whip.Model.from_file(N10, arm_joints=2).nv == 12
    j = tmp_path / "whip.json"
    j.write_text('{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1}}')
    with pytest.raises(ValueError, match="arm_joints with the JSON model file .*expected an MJCF model file"):
        whip.Model.from_file(str(j), arm_joints=2)
    with pytest.raises(ValueError, match="strict with the JSON model file"):
        whip.Model.from_file(str(j), strict=True)


@pytest.mark.parametrize("content, message", [
    ("", "is empty"),
    ("  \n\t", "is empty"),
    ("whip: 3", "starts with 'whip: 3': expected a JSON"),
])
def test_neither_json_nor_mjcf(tmp_path, content, message):
    p = tmp_path / "m.txt"
    p.write_text(content)
    with pytest.raises(ValueError, match=message):
        whip.Model.from_file(str(p))


def test_not_a_regular_file(tmp_path):
    with pytest.raises(ValueError, match="is a folder"):
        whip.Model.from_file(str(tmp_path))
    with pytest.raises(ValueError, match="does not exist"):
        whip.Model.from_file(str(tmp_path / "missing.xml"))
    with pytest.raises(ValueError, match="not a regular file"):
        whip.Model.from_file("/dev/zero")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="not a regular file"):
        whip.Model.from_file(str(fifo))
