"""`ndacatch catch --rrd FILE`: the throw as a Rerun recording, read back with rerun's own reader
(rerun.chunk.RrdReader) and checked against run_trial of the same throw."""

from __future__ import annotations

import collections

import numpy as np
import pyarrow as pa
import pytest
import rerun.chunk

import ndacatch as nc
from ndacatch import cli
from ndacatch.catching.scenario import SCENARIO_DIR

IDEAL = SCENARIO_DIR / "ideal.toml"


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    """(the .rrd's columns by entity path, the same throw's run_trial result) of the ideal paper throw 0."""
    out = tmp_path_factory.mktemp("catch")
    rrd = out / "trial.rrd"
    assert cli.main(["catch", "--scenario", str(IDEAL), "--seed", "0", "--no-plots", "--out", str(out),
                     "--rrd", str(rrd)]) == 0
    columns = collections.defaultdict(lambda: collections.defaultdict(list))
    for chunk in rerun.chunk.RrdReader(rrd).stream().collect().stream():
        batch = chunk.to_record_batch()
        for name in batch.schema.names:
            column = batch.column(name)
            if pa.types.is_temporal(column.type):  # the timelines, as int64 nanoseconds
                column = column.cast(pa.int64())
            columns[chunk.entity_path][name] += column.to_pylist()
    return columns, nc.run_trial(nc.load_scenario(IDEAL), 0)


def hand_links():
    """The NDA Hand's link names."""
    return nc.Hand.from_urdf(str(nc.NDA_HAND_URDF)).link_names


def test_the_recording_has_the_hand_ball_camera_joints_phases_and_contacts(recording):
    columns, _ = recording
    hand = nc.Hand.from_urdf(str(nc.NDA_HAND_URDF))
    expected = {"/world/ball", "/world/ball_estimate", "/world/contacts", "/world/camera0/image",
                "/world/camera0/image/estimate", "/world/hand/pose", "/phase", "/events", "/world/table"}
    expected |= {f"/world/hand/joints/{j}" for j in hand.joint_names}
    expected |= {f"/joints/{j}/{k}" for j in hand.joint_names for k in ("angle", "target")}
    assert expected <= set(columns)
    palm = [p for p in columns if p.startswith("/world/hand/nda_hand/visual_geometries/palm/")]
    assert palm and "Boxes3D:half_sizes" in columns[palm[0]]  # the URDF's palm box


def test_every_tick_is_a_frame_on_one_timeline(recording):
    columns, r = recording
    n = len(r.t)
    images = columns["/world/camera0/image"]
    assert len([b for b in images["EncodedImage:blob"] if b is not None]) == n  # the 1 kHz camera
    assert images["EncodedImage:media_type"][-1] == ["image/jpeg"]
    for path in ("/world/ball", "/world/camera0/image/estimate", "/phase", "/joints/finger1_joint2/angle"):
        times = np.array(columns[path]["time"]) * 1e-9
        np.testing.assert_allclose(times, r.t, atol=1e-9, err_msg=path)


def test_the_recorded_values_are_the_trials(recording):
    columns, r = recording
    ball = np.array([p[0] for p in columns["/world/ball"]["Points3D:positions"]])
    np.testing.assert_allclose(ball, r.ball_true, atol=1e-6)  # stored as float32
    q = np.array([v[0] for v in columns["/joints/finger1_joint2/angle"]["Scalars:scalars"]])
    np.testing.assert_array_equal(q, r.q[:, 1])
    target = np.array([v[0] for v in columns["/joints/finger1_joint2/target"]["Scalars:scalars"]])
    np.testing.assert_array_equal(target, r.q_target[:, 1])
    phase = np.array([v[0] for v in columns["/phase"]["Scalars:scalars"]])
    np.testing.assert_array_equal(phase, r.phase)
    bodies = columns["/world/contacts"]["Points3D:labels"]
    first_table = next(k for k, b in enumerate(bodies) if b and "table" in b)
    first_hand = next(k for k, b in enumerate(bodies) if b and set(b) & set(hand_links()))
    assert r.t[first_table] < r.t_line1  # the bounce, before the hand acts
    assert r.t[first_hand] == r.t_contact  # the referee's first contact
    events = [t for t in columns["/events"]["TextLog:text"]]
    assert any(e[0] == "outcome: caught" for e in events) and r.outcome == nc.Outcome.caught
    assert any("first contact" in e[0] for e in events) and any("preshape" in e[0] for e in events)


def test_without_rerun_the_option_is_a_clear_error(tmp_path, monkeypatch, capsys):
    import sys  # noqa: PLC0415

    monkeypatch.setitem(sys.modules, "rerun", None)
    assert cli.main(["catch", "--scenario", str(IDEAL), "--no-plots", "--out", str(tmp_path),
                     "--rrd", str(tmp_path / "t.rrd")]) != 0
    assert "--rrd needs rerun-sdk" in capsys.readouterr().err
