"""Seed 001's grasp analysis, step by step: the two-finger planar grasp of a bevelled quadrangle.

    .venv/bin/python examples/analyze_grasp.py

Builds the grasp matrix G and the hand Jacobian J of the worked example, prints them, the
grasp properties of the hand + object system (ranks, null-space dimensions, defective,
redundant, controllable), the same for the arm + hand system (J_AHO = [J_HO J_a]) with its
conditions (5.5), (6.2), (6.3), and the manipulability measure sigma.
"""

import numpy as np

import ndacatch as nc


def show(name: str, a: np.ndarray) -> None:
    """Print a matrix with its name and shape."""
    print(f"{name} ({a.shape[0]} x {a.shape[1]}):")
    print(np.array2string(a, precision=4, suppress_small=True))


def main() -> None:
    """Analyse seed 001's example grasp and print every step."""
    ex = nc.examples.seed001_two_finger()
    J_arm = ex.J_arm
    assert J_arm is not None  # seed 001's example carries its one-joint arm
    print(ex.description)
    show("G", ex.G)
    show("J (hand)", ex.J_hand)
    show("J_a (arm)", J_arm)

    hand = nc.analyze_grasp(ex.G, ex.J_hand)
    print("hand + object:", ", ".join(f"{k} {v}" for k, v in hand.to_dict().items()))

    aho = nc.analyze_arm_hand(ex.G, ex.J_hand, J_arm)
    print(f"arm + hand: defective {aho.arm_hand.defective}, redundant {aho.arm_hand.redundant}, "
          f"motion controllable {aho.arm_hand.motion_controllable}, "
          f"condition (5.5) holds {aho.condition_5_5}")

    for name, J in (("hand", ex.J_hand), ("arm + hand", np.hstack([ex.J_hand, J_arm]))):
        m = nc.manipulability(ex.G, J)
        print(f"manipulability ({name}): sigma = {m.sigma:.6g}, eigenvalues {np.round(m.eigenvalues, 6)}")
    print()
    print(nc.grasp.format_report(nc.grasp.grasp_report(ex.G, ex.J_hand, J_arm), "The full report"))


if __name__ == "__main__":
    main()
