"""Built-in grasps: the two-finger example of seed 001 (section 6, Figs. 2-4).

The object translates in the plane (n_v = 2). The left contact is a hard finger on a face
bevelled at 45 degrees, the right one frictionless; each finger is one prismatic joint, and
the arm adds one prismatic joint along the base Y-axis. G is built from the contact normals
with the library's planar builder, which reproduces the printed G^T exactly (tested), and
the Jacobians follow from the finger directions expressed in the contact frames.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ndacatch._core import ContactModel, contact_rows, planar_grasp_matrix


@dataclass(frozen=True)
class GraspExample:
    """A grasp given by G, the hand Jacobian J_hand and optionally an arm Jacobian J_arm."""

    name: str
    G: np.ndarray
    J_hand: np.ndarray
    J_arm: np.ndarray | None
    description: str


def _in_contact_frames(normals: np.ndarray, models, directions: np.ndarray) -> np.ndarray:
    """Rows v_s of a unit world velocity `directions[i]` of contact i, in its planar frame."""
    rows = []
    for n, model, d in zip(normals, models, directions):
        x = n / np.linalg.norm(n)
        y = np.array([-x[1], x[0]])
        rows.extend([x @ d, y @ d][: contact_rows(model, planar=True)])
    return np.array(rows)


def seed001_two_finger() -> GraspExample:
    """Seed 001's example: a quadrangle held by a hard finger (bevelled left face) and a
    frictionless finger (right face), with a one-joint arm moving the hand along Y."""
    s = np.sqrt(0.5)
    normals = np.array([[s, s], [-1.0, 0.0]])  # inward: the bevelled left face, the right face
    points = np.array([[-0.05, -0.01], [0.05, 0.0]])  # irrelevant without rotation
    models = [ContactModel.HARD_FINGER, ContactModel.FRICTIONLESS]
    G = planar_grasp_matrix(points, normals, models, center=(0.0, 0.0), rotation=False)
    # Finger 1 pushes along +X, finger 2 along -X; the arm carries both along +Y.
    finger_1 = _in_contact_frames(normals[:1], models[:1], np.array([[1.0, 0.0]]))
    finger_2 = _in_contact_frames(normals[1:], models[1:], np.array([[-1.0, 0.0]]))
    J_hand = np.zeros((3, 2))
    J_hand[:2, 0] = finger_1
    J_hand[2:, 1] = finger_2
    J_arm = _in_contact_frames(normals, models, np.array([[0.0, 1.0], [0.0, 1.0]]))[:, None]
    return GraspExample(
        name="seed001_two_finger",
        G=G,
        J_hand=J_hand,
        J_arm=J_arm,
        description="Seed 001, section 6: two-finger planar grasp of a bevelled quadrangle "
        "(hard finger left, frictionless right), one prismatic arm joint along Y.",
    )


EXAMPLES = {"seed001_two_finger": seed001_two_finger}
