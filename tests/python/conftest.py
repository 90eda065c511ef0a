"""Analytic grasps shared by the Python tests; bench/ on the path for the tests of its code."""

from __future__ import annotations

import sys
from pathlib import Path

import os

import numpy as np
import pytest
from hypothesis import settings

import ndacatch as nc

# CI draws the same hypothesis examples every run (a new draw there would be a flake that blocks a
# landing); elsewhere each run draws new ones, so local runs keep exploring. Loaded before any test
# module builds its settings, so they all inherit it.
settings.register_profile("ci", derandomize=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

BENCH_DIR = Path(__file__).resolve().parents[2] / "bench"  # not installed: imported from the source tree
sys.path.insert(0, str(BENCH_DIR))


def cartesian_grasp(points, normals, model=nc.ContactModel.HARD_FINGER, center=(0, 0, 0),
                    finger_jacobians=None):
    """G and J for contacts driven by Cartesian fingers (world J_i = I, so J_i = R_i^T),
    or by the given world-frame 3 x k finger Jacobians."""
    points, normals = np.asarray(points, float), np.asarray(normals, float)
    G = nc.grasp_matrix(points, normals, model, center)
    rows = nc.contact_rows(model)
    blocks = []
    for i, n in enumerate(normals):
        R = nc.contact_frame(n)
        Jw = np.eye(3) if finger_jacobians is None else finger_jacobians[i]
        blocks.append((R.T @ Jw)[:rows] if rows <= 3 else np.vstack([R.T @ Jw, np.zeros((1, Jw.shape[1]))]))
    return G, nc.hand_jacobian(blocks)


def ring(m=3, rho=0.031, axis=0):
    """m contacts evenly on a circle of radius rho about world axis `axis`, normals inward."""
    a = 2 * np.pi * np.arange(m) / m
    u, w = [k for k in range(3) if k != axis]
    pts = np.zeros((m, 3))
    pts[:, u], pts[:, w] = rho * np.cos(a), rho * np.sin(a)
    return pts, -pts / rho


@pytest.fixture
def seed001():
    return nc.examples.seed001_two_finger()


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
