"""The command line: analyze from files, clear errors for bad files."""

import json

import numpy as np

from ndacatch import cli

from conftest import cartesian_grasp, ring


def test_analyze_from_npy_and_csv(tmp_path, capsys):
    G, J = cartesian_grasp(*ring(3))
    np.save(tmp_path / "G.npy", G)
    np.savetxt(tmp_path / "J.csv", J, delimiter=",")
    assert cli.main(["analyze", "--G", str(tmp_path / "G.npy"), "--J", str(tmp_path / "J.csv"), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["hand"]["motion_controllable"] is True and "arm_hand" not in rep
    assert rep["hand"]["manipulability"]["sigma"] == pytest_approx(1 / 3)


def pytest_approx(x):
    import pytest

    return pytest.approx(x, rel=1e-9)


def test_bad_files_are_user_errors(tmp_path, capsys):
    (tmp_path / "bad.csv").write_text("1,2\n3,x\n")
    np.save(tmp_path / "G.npy", np.ones((6, 9)))
    assert cli.main(["analyze", "--G", str(tmp_path / "G.npy"), "--J", str(tmp_path / "bad.csv")]) == 2
    assert "--J: cannot read" in capsys.readouterr().err
    assert cli.main(["analyze", "--G", str(tmp_path / "G.npy"), "--J", str(tmp_path / "none.npy")]) == 2
    assert "no such file" in capsys.readouterr().err
    np.save(tmp_path / "J.npy", np.ones((8, 9)))
    assert cli.main(["analyze", "--G", str(tmp_path / "G.npy"), "--J", str(tmp_path / "J.npy")]) == 2
    assert "J must have as many rows" in capsys.readouterr().err
    assert cli.main(["analyze", "--G", str(tmp_path / "G.npy")]) == 2
