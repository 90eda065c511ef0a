"""Fuzzing the TOML scenario loader and the URDF hand loader (hypothesis): the shipped files
truncated at random bytes, with bytes flipped, lines deleted or duplicated, values replaced by
wrong types, huge numbers and NaN/inf; deep nesting, binary junk, entity bombs, missing files and
directories. Each gives the documented ValueError (a UnicodeError is one) or a valid object, and a
valid object runs: a scenario's trial, a hand's kinematics and world. NDACATCH_FUZZ_EXAMPLES
scales the examples."""

from __future__ import annotations

import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ndacatch as nc
from ndacatch import _core, catching
from fuzzing import COUNTS, FUZZ, finite, fuzz_hang_guard, fuzz_report  # noqa: F401 (autouse fixtures)

SCENARIOS = {p.name: p.read_bytes() for p in sorted(catching.SCENARIO_DIR.glob("*.toml"))}
URDF = nc.NDA_HAND_URDF.read_bytes()
PAPER = nc.load_scenario()
PAPER_KEY = catching.scenario._planner_key(PAPER)



@st.composite
def mutated(draw, original: bytes, values):
    """The original file with one to three edits: truncated, a byte flipped, a line deleted or
    duplicated, a value replaced, junk inserted."""
    data = original
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["truncate", "flip", "delete", "duplicate", "value", "value", "junk"]))
        lines = data.split(b"\n")
        if kind == "truncate":
            data = data[:draw(st.integers(0, len(data)))]
        elif kind == "flip" and data:
            i = draw(st.integers(0, len(data) - 1))
            data = data[:i] + bytes([data[i] ^ draw(st.integers(1, 255))]) + data[i + 1:]
        elif kind in ("delete", "duplicate") and lines:
            i = draw(st.integers(0, len(lines) - 1))
            lines[i:i + 1] = [] if kind == "delete" else [lines[i], lines[i]]
            data = b"\n".join(lines)
        elif kind == "value":
            data = draw(values(data))
        else:
            i = draw(st.integers(0, len(data)))
            data = data[:i] + draw(st.binary(max_size=40)) + data[i:]
    return data


# ------------------------------------------------------------------ TOML scenarios
TOML_VALUES = ["nan", "inf", "-inf", "+nan", "1e308", "-1e308", "1e-320", "9223372036854775807",
               "-9223372036854775808", "4294967552", "0", "-1", "1", "0.0", '"abc"', '""', "true", "[]", "[1, 2, 3]",
               "[1, 2]", '[1, "a", 3]', "[nan, 0, 0]", "{a = 1}", "1979-05-27", "07:32:00", "[[1], [2], [3]]"]


def toml_value(data: bytes):
    """Replace the value of one `key = value` line."""
    spans = [m.span(1) for m in re.finditer(rb"^\s*[A-Za-z_0-9]+\s*=\s*([^\n#]*)", data, re.M)]
    if not spans:
        return st.just(data)
    return st.tuples(st.sampled_from(spans), st.sampled_from(TOML_VALUES) | st.floats().map(repr)).map(
        lambda sv: data[:sv[0][0]] + sv[1].encode() + data[sv[0][1]:])


def scenario_ok(s):
    assert isinstance(s, nc.Scenario) and isinstance(s.mode, nc.Mode)
    finite([s.duration, s.lines, s.ball_radius, s.table_top_z, s.release, s.camera, s.control, s.perturbations])
    assert len(s.planner.z_c) >= 1
    # A valid scenario runs, when its plan is the cached one (a new plan costs 0.4 s and more).
    if catching.scenario._planner_key(s) == PAPER_KEY and s.duration <= 2.0 and (s.hand_urdf or "") == "":
        COUNTS["scenario trial run"] += 1
        r = nc.run_trial(s, 0, log=False)
        assert isinstance(r.outcome, nc.Outcome)


def load_text(data: bytes):
    COUNTS["scenario text"] += 1
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return None  # a str cannot carry it: the file path below sees these bytes
    try:
        s = _core._load_scenario_string(text, "fuzz.toml")
    except ValueError as err:
        assert str(err).strip()
        return None
    scenario_ok(s)
    return s


@FUZZ
@given(data=st.data())
def test_mutated_scenarios(data, tmp_path_factory):
    name = data.draw(st.sampled_from(sorted(SCENARIOS)), label="file")
    text = data.draw(mutated(SCENARIOS[name], toml_value), label="text")
    load_text(text)
    path = tmp_path_factory.mktemp("toml") / name
    path.write_bytes(text)
    COUNTS["scenario file"] += 1
    try:
        s = nc.load_scenario(path)
    except ValueError as err:
        assert "scenario" in str(err), err  # every message says where: "scenario: <file>:line:col: ..."
        return
    scenario_ok(s)


@pytest.mark.parametrize("text,match", [
    ("x = " + "[" * 100000 + "]" * 100000, "nested value depth"),
    ("x = " + "{a = " * 100000 + "1" + "}" * 100000, "nested value depth"),
    ("[" + ".".join(["a"] * 5000) + "]", "unknown key"),
    ("[ball]\nradius = 0.031\n" * 2, "cannot redefine"),
    ("\x00\x01\x02", "scenario"),
    ("[planner]\nz_step = 1e-300", "more than 1000 candidates"),
    ("[planner]\ny_min = 0.0\ny_max = 1.0\ny_step = 1e-300", "more than 50 lateral rows"),
    ("[camera]\nwidth = 4294967552", "integer out of range"),
    ("duration = nan", "duration: must be finite"),
    ("hand_urdf = '/nonexistent/hand.urdf'", None),  # loads; the trial's hand load fails below
])
def test_hostile_scenarios(text, match):
    COUNTS["scenario hostile"] += 1
    if match is None:
        s = _core._load_scenario_string(text)
        with pytest.raises(ValueError, match="cannot read URDF file"):
            nc.run_trial(s, 0)
        return
    with pytest.raises(ValueError, match=match):
        _core._load_scenario_string(text)


def test_missing_file_directory_and_binary(tmp_path):
    COUNTS["scenario hostile"] += 3
    with pytest.raises(ValueError, match="no scenario file"):
        nc.load_scenario(tmp_path / "missing.toml")
    with pytest.raises(ValueError, match="no scenario file"):
        nc.load_scenario(tmp_path)
    (tmp_path / "junk.toml").write_bytes(bytes(range(256)) * 64)
    with pytest.raises(ValueError, match="scenario"):
        nc.load_scenario(tmp_path / "junk.toml")


# ------------------------------------------------------------------ URDF hands
URDF_VALUES = ["nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e-320", "abc", "", "1 2", "0 0 0 0", "0 0 nan",
               "1e308 1e308 1e308", "&amp;", "&lt;", "finger1_tip", "palm", "prismatic", "floating", "continuous"]


def urdf_value(data: bytes):
    """Replace the value of one attribute."""
    spans = [m.span(1) for m in re.finditer(rb'=\s*"([^"]*)"', data)]
    if not spans:
        return st.just(data)
    return st.tuples(st.sampled_from(spans), st.sampled_from(URDF_VALUES) | st.floats().map(repr)).map(
        lambda sv: data[:sv[0][0]] + sv[1].encode() + data[sv[0][1]:])


def hand_ok(h):
    assert isinstance(h, nc.Hand) and h.n_fingers >= 1 and h.n_joints >= 1
    q = h.mid_range()
    finite([h.joint_limits, h.velocity_limits, h.effort_limits, h.total_mass, q, h.fingertip_radii])
    assert h.total_mass >= 0 and min(h.fingertip_radii) > 0
    for link in range(len(h.link_names)):
        finite([h.link_pose(q, link), h.point_jacobian(q, link, (0, 0, 0)), h.angular_jacobian(q, link)])
    # The world builds a Bullet multibody from it and steps it.
    COUNTS["urdf world"] += 1
    w = nc.World(h)
    w.set_joint_targets(h.joint_limits[:, 1])
    w.step(20)
    finite([w.q, w.qd, w.ball_position])


def load_urdf(fn, arg):
    try:
        h = fn(arg)
    except (ValueError, TypeError) as err:  # a str with lone surrogates: pybind11's TypeError
        assert str(err).strip()
        return None
    hand_ok(h)
    return h


@FUZZ
@given(data=st.data())
def test_mutated_urdfs(data, tmp_path_factory):
    xml = data.draw(mutated(URDF, urdf_value), label="xml")
    COUNTS["urdf string"] += 1
    load_urdf(nc.Hand.from_urdf_string, xml.decode("utf-8", errors="surrogateescape"))
    path = tmp_path_factory.mktemp("urdf") / "hand.urdf"
    path.write_bytes(xml)
    COUNTS["urdf file"] += 1
    load_urdf(nc.Hand.from_urdf, str(path))


TEXT = URDF.decode()


def lol(levels=9):
    ents = '<!ENTITY l0 "lol">' + "".join(f'<!ENTITY l{i} "{("&l%d;" % (i - 1)) * 10}">' for i in range(1, levels + 1))
    return f'<?xml version="1.0"?><!DOCTYPE r [{ents}]><robot name="&l{levels};"><link name="a"/></robot>'


@pytest.mark.parametrize("xml,match", [
    (lol(), "DOCTYPE"),  # billion laughs
    ('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><robot name="&x;"/>', "DOCTYPE"),
    ("<robot name='x'>" + "<a>" * 300000 + "</a>" * 300000 + "</robot>", "nested more than"),
    (TEXT.replace('<parent link="palm"/>\n    <child link="finger1_knuckle"/>',
                  '<parent link="finger1_tip"/>\n    <child link="finger1_knuckle"/>'), "not connected to the root"),
    (TEXT.replace('<child link="finger1_knuckle"/>', '<child link="ghost"/>'), "ghost"),
    (TEXT.replace('<origin xyz="0 0 -0.045"', '<origin xyz="nan 0 -0.045"'), "nan"),
    (TEXT.replace('<mass value="0.03"/>', '<mass value="-0.03"/>'), "negative mass"),
    (TEXT.replace('<mass value="0.03"/>', '<mass value="abc"/>'), "not a float"),
    (TEXT.replace('<mass value="0.03"/>', '<mass value="1e308"/>'), "above 1000 kg"),  # Bullet overflows on it
    (re.sub(r'<sphere radius="[^"]*"', '<sphere radius="0"', TEXT), "must be positive"),
    ("", "malformed URDF"),
    ("\x00\xff" * 1000, "malformed URDF"),
    ("<robot name='x'><link name='a'/>", "malformed URDF"),
])
def test_hostile_urdfs(xml, match):
    COUNTS["urdf hostile"] += 1
    with pytest.raises(ValueError, match=match):
        nc.Hand.from_urdf_string(xml)


def test_zero_masses_give_a_working_hand():
    COUNTS["urdf hostile"] += 1
    h = nc.Hand.from_urdf_string(re.sub(r'<mass value="[^"]*"/>', '<mass value="0"/>', TEXT))
    assert h.total_mass == 0
    hand_ok(h)


def test_missing_file_and_directory(tmp_path):
    COUNTS["urdf hostile"] += 2
    with pytest.raises(ValueError, match="cannot read URDF file"):
        nc.Hand.from_urdf(str(tmp_path / "missing.urdf"))
    with pytest.raises(ValueError, match="is a directory"):
        nc.Hand.from_urdf(str(tmp_path))
