"""Mode and Outcome: enums in Python, their names the strings of the TOML files and records."""

import pytest

import ndacatch as nc


def test_names_are_the_record_strings():
    assert [m.name for m in nc.Mode] == ["paper", "predictive", "arm"]
    assert tuple(o.name for o in nc.Outcome) == nc.OUTCOMES
    assert nc.OUTCOMES == ("caught", "missed", "bounced_off", "dropped", "late", "lost_track", "out_of_reach", "slipped")
    assert nc.Outcome["bounced_off"] is nc.Outcome.bounced_off


def test_with_mode_takes_a_mode_or_its_name():
    s = nc.load_scenario()
    assert s.mode is nc.Mode.paper
    assert s.with_mode(nc.Mode.predictive).mode is nc.Mode.predictive
    assert s.with_mode("arm").mode is nc.Mode.arm
    assert "mode='predictive'" in repr(s.with_mode("predictive"))
    with pytest.raises(ValueError, match=r'scenario: mode: must be "paper", "predictive" or "arm", got "magic"'):
        s.with_mode("magic")
    with pytest.raises(TypeError, match="incompatible"):
        s.with_mode(1)


def test_summary_writes_the_outcome_name():
    r = nc.run_trial(nc.load_scenario(), 0, log=False)
    assert isinstance(r.outcome, nc.Outcome)
    assert nc.trial_summary(r)["outcome"] == r.outcome.name
