"""A catching trial as a Rerun recording (the optional `rerun` extra): `ndacatch catch --rrd FILE`.

The trial is stepped a tick at a time (the same trial run_trial runs) and logged on one
timeline, `time` (simulated seconds, a row per 1 kHz tick):

- world/hand: the hand from its URDF (rerun.urdf.UrdfTree: its links' shapes and fixed
  transforms), moved by a Transform3D per joint (world/hand/joints/<joint>) at the simulated
  angles, and the palm's pose in the world (world/hand/pose, which moves in arm mode);
- world/ball (true centre, a sphere of the ball's radius), world/ball_estimate (the estimate the
  controller got), world/contacts (the ball's contact points, labelled with the body touched: a hand link, 'table'
  or 'backdrop');
- world/table, world/lines (lines 1, 2 and 3 at the hand's height): static scenery;
- world/camera<i>: each camera's pose and pinhole model, its image every tick
  (world/camera<i>/image, JPEG) and the tracker's measured ball centre in it
  (world/camera<i>/image/estimate);
- joints/<joint>/angle and joints/<joint>/target (rad), phase (0 standby, 1 pre-shape,
  2 catching, 3 holding), and events: a text log of the phase changes, the first contact and
  the outcome.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ndacatch import _core
from ndacatch.catching.scenario import scenario_hand, scenario_plan
from ndacatch._core import PHASES
from ndacatch.data import NDA_HAND_URDF

JPEG_QUALITY = 90  # the images are for eyes: raw 1 kHz frames would be ~65 kB each


def record_trial(scenario, seed: int, path, *, jpeg_quality: int = JPEG_QUALITY):
    """Run trial `seed` of `scenario` and write it to `path` (.rrd); returns its TrialResult."""
    import rerun as rr  # noqa: PLC0415 - the optional extra

    hand, plan = scenario_hand(scenario), scenario_plan(scenario)
    trial = _core.Trial(scenario, hand, plan, seed)
    rec = rr.RecordingStream("ndacatch", recording_id=f"{scenario.name}-{scenario.mode.name}-{seed}")
    rec.save(str(Path(path)))
    urdf = _log_scenery(rec, rr, scenario, trial)
    touched = False
    while not trial.done:
        trial.begin_tick()
        t = trial.world.time
        rec.set_time("time", duration=t)
        contacts = _log_tick(rec, rr, trial, jpeg_quality)
        phase = trial.phase
        trial.end_tick()
        if trial.phase != phase:
            rec.log("events", rr.TextLog(f"{t * 1e3:.0f} ms: {PHASES[trial.phase]}", level="INFO"))
        if not touched and any(c.link >= 0 for c in contacts):
            rec.log("events", rr.TextLog(f"{t * 1e3:.0f} ms: first contact with the hand", level="INFO"))
            touched = True
    result = trial.result()
    _log_series(rec, rr, urdf, hand, result)
    rec.log("events", rr.TextLog(f"outcome: {result.outcome.name} {result.detail}".strip(), level="INFO"))
    rec.flush()
    return result


def _log_scenery(rec, rr, scenario, trial):
    """The static parts: the hand's URDF, the table, the lines, the cameras; returns the UrdfTree."""
    from rerun.urdf import UrdfTree  # noqa: PLC0415

    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    urdf = UrdfTree.from_file_path(scenario.hand_urdf or str(NDA_HAND_URDF), entity_path_prefix="world/hand")
    urdf.log_to_recording(rec)
    top = scenario.table_top_z
    rec.log("world/table", rr.Boxes3D(centers=[[0.45, 0.0, top - 0.01]], half_sizes=[[0.4, 0.3, 0.01]],
                                      colors=[[90, 90, 90]]), static=True)
    x1, x2, x3 = scenario.lines
    rec.log("world/lines", rr.LineStrips3D([[[x, -0.1, 0.0], [x, 0.1, 0.0]] for x in (x1, x2, x3)],
                                           labels=["line 1", "line 2", "line 3"], colors=[[255, 200, 0]]),
            static=True)
    for i in range(trial.cameras):
        cam = trial.camera(i)
        pose = np.asarray(cam.pose)
        rec.log(f"world/camera{i}", rr.Transform3D(translation=pose[:3, 3], mat3x3=pose[:3, :3]), static=True)
        rec.log(f"world/camera{i}/image", rr.Pinhole(image_from_camera=cam.K, width=cam.width, height=cam.height,
                                                     camera_xyz=rr.ViewCoordinates.RDF), static=True)
    return urdf


def _log_tick(rec, rr, trial, jpeg_quality: int) -> list:
    """This tick's images, tracker estimates, ball, palm pose and contacts; returns the contacts."""
    w = trial.world
    for i in range(trial.cameras):
        rec.log(f"world/camera{i}/image", rr.Image(trial.image(i)).compress(jpeg_quality=jpeg_quality))
        m = trial.measurement(i)
        rec.log(f"world/camera{i}/image/estimate",
                rr.Points2D([[m.u, m.v]] if m.found else np.zeros((0, 2)), radii=3.0, colors=[[255, 40, 40]]))
    rec.log("world/ball", rr.Points3D([w.ball_position], radii=w.ball_radius, colors=[[250, 120, 30]]))
    obs = trial.observation_vector()
    rec.log("world/ball_estimate", rr.Points3D(obs[None, 2:5] if obs[1] > 0.5 else np.zeros((0, 3)),
                                               radii=0.004, colors=[[255, 40, 40]]))
    hand = w.hand
    palm = np.asarray(hand.link_pose(w.q, hand.palm_link))
    rec.log("world/hand/pose", rr.Transform3D(translation=palm[:3, 3], mat3x3=palm[:3, :3], parent_frame="tf#/world",
                                              child_frame=hand.palm_link))  # the URDF tree's root frame
    contacts = w.contacts()
    points = [c.point for c in contacts]
    rec.log("world/contacts", rr.Points3D(points if points else np.zeros((0, 3)), radii=0.003, colors=[[0, 200, 255]],
                                          labels=[c.body for c in contacts]))
    return contacts


def _log_series(rec, rr, urdf, hand, result) -> None:
    """The 1 kHz logs as columns: joint transforms, angles, targets, the phase."""
    time = rr.TimeColumn("time", duration=result.t)
    joints = {j.name: j for j in urdf.joints()}
    for k, name in enumerate(hand.joint_names):
        rec.send_columns(f"world/hand/joints/{name}", indexes=[time],
                         columns=joints[name].compute_transform_columns(result.q[:, k], clamp=False))
        rec.send_columns(f"joints/{name}/angle", indexes=[time], columns=rr.Scalars.columns(scalars=result.q[:, k]))
        rec.send_columns(f"joints/{name}/target", indexes=[time],
                         columns=rr.Scalars.columns(scalars=result.q_target[:, k]))
    rec.send_columns("phase", indexes=[time], columns=rr.Scalars.columns(scalars=result.phase.astype(np.float64)))
