"""Campaigns: records written as trials finish, resumption, executors, the summary."""

import functools
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from ndacatch import OUTCOMES as nc_outcomes
from ndacatch import campaign
from ndacatch.catching import SCENARIO_DIR

LATERAL = SCENARIO_DIR / "lateral.toml"


@pytest.mark.parametrize("k,n,lo,hi", [
    (5, 10, 0.2366, 0.7634),  # textbook values (Newcombe 1998 / Wilson 1927)
    (0, 10, 0.0, 0.2775),
    (10, 10, 0.7225, 1.0),
    (15, 20, 0.5313, 0.8881),
    (81, 263, 0.2553, 0.3662),
])
def test_wilson_interval(k, n, lo, hi):
    w = campaign.wilson95(k, n)
    assert w[0] == pytest.approx(lo, abs=1e-4) and w[1] == pytest.approx(hi, abs=1e-4)


def _records(out):
    return sorted(campaign.read_records(out), key=lambda r: r["trial"])


def test_records_summary_and_resume(tmp_path):
    out = tmp_path / "c"
    s = campaign.run_campaign(LATERAL, 6, 100, out, workers=1, progress=False)
    recs = _records(out)
    assert [r["trial"] for r in recs] == list(range(6)) and [r["seed"] for r in recs] == list(range(100, 106))
    for r in recs:
        assert r["outcome"] in nc_outcomes
        assert set(r["perturbations"]) >= {"lateral_velocity", "release_offset", "restitution"}
    assert s["trials"] == 6 and s["caught"] == sum(r["outcome"] == "caught" for r in recs)
    assert json.loads((out / campaign.SUMMARY).read_text())["wilson95"] == list(campaign.wilson95(s["caught"], 6))
    # A kill in the middle of a write leaves a partial line; two records are lost.
    lines = (out / campaign.RECORDS).read_text().splitlines()
    (out / campaign.RECORDS).write_text("\n".join(lines[:3]) + "\n" + lines[3][:25])
    campaign.run_campaign(LATERAL, 6, 100, out, workers=1, progress=False)
    again = _records(out)
    assert [r["trial"] for r in again] == list(range(6))  # every trial exactly once
    assert again == recs  # and the same records


def test_a_mode_given_as_an_enum_resumes_like_its_name(tmp_path):
    import ndacatch as nc  # noqa: PLC0415

    out = tmp_path / "m"
    campaign.run_campaign(LATERAL, 2, 0, out, mode=nc.Mode.predictive, progress=False)
    s = campaign.run_campaign(LATERAL, 3, 0, out, mode="predictive", progress=False)
    recs = _records(out)
    assert [(r["mode"], r["trial"]) for r in recs] == [("predictive", i) for i in range(3)]  # none run twice
    assert s["trials"] == 3
    campaign.run_campaign(LATERAL, 3, 0, out, mode=nc.Mode.predictive, progress=False)
    assert len(_records(out)) == 3


def test_same_records_from_1_and_2_workers_and_dask(tmp_path):
    campaign.run_campaign(LATERAL, 6, 7, tmp_path / "one", workers=1, progress=False)
    campaign.run_campaign(LATERAL, 6, 7, tmp_path / "two", workers=2, progress=False)
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        campaign.run_campaign(LATERAL, 6, 7, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    one = _records(tmp_path / "one")
    assert one == _records(tmp_path / "two") == _records(tmp_path / "dask")


def test_a_killed_campaign_resumes_with_every_trial_once(tmp_path):
    out = tmp_path / "k"
    cmd = [sys.executable, "-m", "ndacatch", "campaign", "--scenario", str(LATERAL), "--trials", "12", "--seed", "3",
           "--workers", "2", "--quiet", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 60
    while time.time() < deadline and len(campaign.read_records(out)) < 3:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the campaign and its workers, mid-trial
    proc.wait()
    assert 0 < len(campaign.read_records(out)) < 12
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    trials = [r["trial"] for r in campaign.read_records(out)]
    assert sorted(trials) == list(range(12))


def test_report_and_bad_arguments(tmp_path, capsys):
    from ndacatch import cli

    out = tmp_path / "r"
    assert cli.main(["campaign", "--scenario", str(LATERAL), "--trials", "4", "--quiet", "--out", str(out)]) == 0
    assert cli.main(["report", str(out)]) == 0
    assert (out / "report.png").read_bytes()[:4] == b"\x89PNG"
    assert "caught" in capsys.readouterr().out
    assert cli.main(["report", str(tmp_path / "empty")]) == 2
    with pytest.raises(ValueError, match="trials"):
        campaign.run_campaign(LATERAL, 0, 0, tmp_path / "x")
    with pytest.raises(ValueError, match="mode"):
        campaign.run_campaign(LATERAL, 2, 0, tmp_path / "x", mode="magic")


def _record_or_die(marker, index, seed):
    """The campaign's record of a trial, except that the worker running trial 4 SIGKILLs itself
    once, simulated but not yet recorded (the marker file says that it happened)."""
    rec = campaign.trial_record(index, seed)
    if index == 4 and not os.path.exists(marker):
        with open(marker, "w") as fh:
            fh.write("killed")
        os.kill(os.getpid(), signal.SIGKILL)
    return rec


def test_a_killed_worker_does_not_lose_or_repeat_a_trial(tmp_path):
    marker = tmp_path / "killed"
    s = campaign.run_campaign(LATERAL, 10, 11, tmp_path / "w", workers=2, progress=False,
                              record=functools.partial(_record_or_die, str(marker)))
    assert marker.exists()  # the worker running trial 4 was SIGKILLed mid-trial
    recs = campaign.read_records(tmp_path / "w")
    trials = [r["trial"] for r in recs]
    assert len(trials) == 10 and sorted(trials) == list(range(10)) and s["trials"] == 10  # each exactly once
    # and each record is the one an undisturbed run writes (the killed trial re-ran from its seed)
    campaign.run_campaign(LATERAL, 10, 11, tmp_path / "ref", workers=1, progress=False)
    assert sorted(recs, key=lambda r: r["trial"]) == _records(tmp_path / "ref")


def test_reach95_and_deviation_table_on_known_records():
    from ndacatch.campaign import deviation_table, reach95

    recs = ([{"lateral_deviation": 0.005, "outcome": "caught"}] * 10 + [{"lateral_deviation": -0.015,
            "outcome": "caught"}] * 10 + [{"lateral_deviation": 0.025, "outcome": "caught"}] * 5
            + [{"lateral_deviation": 0.025, "outcome": "missed"}] * 5)
    # Within 20 mm: 20/20; within 30 mm: 25/30 = 83 %.
    assert reach95(recs) == pytest.approx(0.02)
    assert deviation_table(recs)["paper"] == [(0.0, 10, 10), (0.01, 10, 10), (0.02, 5, 10)]
    assert reach95([{"lateral_deviation": None, "outcome": "caught"}]) is None


def test_summary_has_the_achieved_epsilon_of_the_catches():
    recs = ([{"outcome": "caught", "sigma_achieved": 0.1, "epsilon_achieved": e} for e in (0.0, 0.1, 0.2, 0.3, 0.4)]
            + [{"outcome": "missed", "sigma_achieved": None, "epsilon_achieved": None}])
    eps = campaign.summarize(recs)["epsilon_achieved"]
    assert eps["median"] == pytest.approx(0.2)  # the catch without force closure (0) counts
    assert eps["p5"] == pytest.approx(0.02) and eps["p95"] == pytest.approx(0.38)  # numpy's linear percentiles
    assert "epsilon_achieved" not in campaign.summarize(recs[-1:])


def test_summary_has_how_the_ball_met_the_hand_over_every_contact():
    # Contact figures count for every trial with a contact, caught or not; None (no contact) does not.
    recs = [{"outcome": o, "contact_speed": v, "peak_impact_force": 10 * v, "held_time": h}
            for o, v, h in (("caught", 1.0, 0.5), ("bounced_off", 2.0, 0.1), ("slipped", 3.0, 0.3))]
    recs.append({"outcome": "missed", "contact_speed": None, "peak_impact_force": None, "held_time": None})
    s = campaign.summarize(recs)
    assert s["contact_speed"]["median"] == pytest.approx(2.0)
    assert s["contact_speed"]["p5"] == pytest.approx(1.1) and s["contact_speed"]["p95"] == pytest.approx(2.9)
    assert s["peak_impact_force"]["median"] == pytest.approx(20.0)
    assert s["held_time"]["median"] == pytest.approx(0.3)
    assert s["outcomes"] == {"caught": 1, "bounced_off": 1, "slipped": 1, "missed": 1}


def test_a_trial_record_says_how_the_ball_met_the_hand():
    import ndacatch as nc
    from ndacatch.catching.scenario import scenario_hand
    from ndacatch.catching.summary import trial_summary

    sc = nc.load_scenario().with_mode("predictive")
    r = nc.run_trial(sc, 1, log=False)  # the README's throw: caught
    d = trial_summary(r, sc)
    assert d["outcome"] == "caught"
    assert d["first_link"] == r.first_link and d["first_link"] in scenario_hand(sc).link_names
    assert d["contact_speed"] == pytest.approx(r.contact_speed) and 0.2 < d["contact_speed"] < 6.0
    assert d["peak_impact_force"] > 0
    assert d["held_time"] == pytest.approx(sc.control["hold_time"])  # caught: held to the judging time
