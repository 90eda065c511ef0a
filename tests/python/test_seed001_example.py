"""Seed 001's two-finger example through the Python API (the C++ suite checks every
statement from the printed matrices; here: that the library's builders reproduce those
matrices, and the Python results and the CLI report agree with them)."""

import json
import subprocess
import sys

import numpy as np

import ndacatch as nc

S = np.sqrt(0.5)
GT_PRINTED = np.array([[S, S], [-S, S], [-1, 0]])
J_PRINTED = np.array([[S, 0], [-S, 0], [0, 1]])
JAHO_PRINTED = np.array([[S, 0, S], [-S, 0, S], [0, 1, 0]])


def test_builders_reproduce_the_printed_matrices(seed001):
    np.testing.assert_allclose(seed001.G.T, GT_PRINTED, atol=1e-15)
    np.testing.assert_allclose(seed001.J_hand, J_PRINTED, atol=1e-15)
    np.testing.assert_allclose(nc.arm_hand_jacobian(seed001.J_hand, seed001.J_arm), JAHO_PRINTED, atol=1e-15)
    np.testing.assert_allclose(seed001.G @ JAHO_PRINTED, [[1, -1, 0], [0, 0, 1]], atol=1e-15)


def test_properties(seed001):
    ho = nc.analyze_grasp(seed001.G, seed001.J_hand)
    assert (ho.rank_G, ho.rank_J, ho.rank_GJ, ho.dim_null_Gt, ho.dim_null_J) == (2, 2, 1, 0, 0)
    assert ho.sufficient and not ho.indeterminate and ho.defective and not ho.redundant
    assert not ho.motion_controllable
    # Seed's AHO point 3 says the HO system could not control internal forces; by the
    # criterion N(G) ∩ N(J^T) = 0 it can (the two lines differ).
    assert ho.internal_forces_controllable
    n = ho.null_G[:, 0] / ho.null_G[2, 0]
    np.testing.assert_allclose(n, [1 / np.sqrt(2), -1 / np.sqrt(2), 1], atol=1e-12)
    r = nc.analyze_arm_hand(seed001.G, seed001.J_hand, seed001.J_arm)
    assert not r.arm_hand.defective and not r.arm_hand.redundant and r.arm_hand.motion_controllable
    assert r.condition_5_5 and r.condition_6_2 and r.condition_6_3
    assert r.dim_null_Jt_arm == 2  # the seed prints one vector of this 2-D space
    # The seed prints N((G J_a)^T) = [0 1]^T; the null space of [0 1] is span [1 0].
    np.testing.assert_allclose(np.abs(r.null_GJ_arm_t[:, 0]), [1, 0], atol=1e-12)


def test_cli_analyze_default_prints_both_systems():
    out = subprocess.run([sys.executable, "-m", "ndacatch", "analyze"], capture_output=True, text=True,
                         check=True).stdout
    assert "HO (hand)" in out and "AHO (arm + hand)" in out
    line = next(l for l in out.splitlines() if l.startswith("defective"))
    assert line.split()[-2:] == ["yes", "no"]
    assert "(6.3)" in out and "holds" in out


def test_cli_analyze_json():
    out = subprocess.run([sys.executable, "-m", "ndacatch", "analyze", "--json"], capture_output=True,
                         text=True, check=True).stdout
    rep = json.loads(out)
    assert rep["hand"]["defective"] is True and rep["arm_hand"]["defective"] is False
    np.testing.assert_allclose(rep["hand"]["manipulability"]["eigenvalues"], [0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(rep["arm_hand"]["manipulability"]["eigenvalues"], [1.0, 0.5], atol=1e-12)
    assert rep["condition_5_5"] == {"holds": True, "lhs": 1, "n_qa": 1}
