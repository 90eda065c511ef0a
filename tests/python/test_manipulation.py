"""The manipulation phase after a catch: the controller's quantities, one held ball moved in the
ideal world, the scenario section's errors and the campaign summary's statistics."""

from __future__ import annotations

import json

import numpy as np
import pytest

import ndacatch as nc
from ndacatch.campaign.manipulation import bootstrap_ci95, manipulation_summary, spearman
from ndacatch.catching import SCENARIO_DIR


def test_spearman_matches_scipy_on_a_fixed_sample_with_ties():
    """Our rank correlation equals scipy.stats.spearmanr, ties included."""
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(7)
    x = rng.normal(size=60)
    y = 0.5 * x + rng.normal(size=60)
    y[::5] = np.round(y[::5])  # some ties
    x[:6] = x[0]
    assert spearman(x, y) == pytest.approx(stats.spearmanr(x, y).statistic, abs=1e-12)
    assert spearman([1, 2], [2, 1]) is None
    assert spearman([1, 1, 1], [1, 2, 3]) is None


def test_bootstrap_interval_brackets_rho_and_is_reproducible():
    """The bootstrap interval holds the sample's rho and is the same for the same records."""
    rng = np.random.default_rng(3)
    x = rng.normal(size=80)
    y = x + rng.normal(size=80)
    lo, hi = bootstrap_ci95(x, y, resamples=400)
    assert lo < spearman(x, y) < hi
    assert bootstrap_ci95(x, y, resamples=400) == [lo, hi]


def _record(sigma, success, grasp="planned"):
    """A trial record with a manipulation dict."""
    return {"outcome": "caught", "manipulation": {
        "grasp": grasp, "sigma_achieved": sigma, "sigma_planned": 2 * sigma, "success": success,
        "all_success": success == 1.0, "task_time": 0.1 + 0.1 * (1 - success), "tracking_error": 1.0, "slip": 0.2,
        "friction_margin": 1.0, "tasks": [{"name": "+x", "success": success == 1.0}]}}


def test_summary_section_has_rates_correlations_and_quartiles():
    """success_rate, spearman (rho, ci95) per measure, by_sigma_quartile and the sigma range."""
    stats = pytest.importorskip("scipy.stats")
    recs = [_record(s, 1.0 if s > 0.5 else 0.0) for s in np.linspace(0.1, 0.9, 8)]
    recs.append({"outcome": "dropped"})
    m = manipulation_summary(recs, resamples=200)
    assert m["trials"] == 8
    assert m["success_rate"] == pytest.approx(0.5)
    assert m["by_sigma_quartile"] == [0.0, 0.0, 1.0, 1.0]
    assert m["sigma_range"] == [pytest.approx(0.1), pytest.approx(0.9)]
    x = np.linspace(0.1, 0.9, 8)
    rho = stats.spearmanr(x, (x > 0.5).astype(float)).statistic
    assert m["spearman"]["success"]["rho"] == pytest.approx(rho)
    assert len(m["spearman"]["success"]["ci95"]) == 2
    assert m["spearman"]["task_time"]["rho"] == pytest.approx(-rho)
    assert set(m["spearman"]) == {"success", "task_time", "tracking_error", "slip", "friction_margin"}
    assert m["spearman_planned"]["success"]["rho"] == pytest.approx(rho)
    assert m["by_planned_sigma_quartile"] == [0.0, 0.0, 1.0, 1.0]
    assert m["by_task"]["+x"]["success_rate"] == pytest.approx(0.5)
    # A catch held by two fingers has no achieved sigma: it counts for the planned one only.
    recs.append(_record(0.05, 1.0))
    recs[-1]["manipulation"]["sigma_achieved"] = None
    m2 = manipulation_summary(recs, resamples=50)
    assert m2["trials"] == 9 and m2["sigma_defined"] == 8
    assert m2["spearman"]["success"]["n"] == 8 and m2["spearman_planned"]["success"]["n"] == 9
    assert manipulation_summary([{"outcome": "missed"}]) is None
    assert json.dumps(m)


def test_joint_rates_and_internal_forces_through_python():
    """qdot = J^+ G^T nu solves J qdot = G^T nu for a square full-rank J; G @ internal = 0."""
    a = 2 * np.pi * np.arange(3) / 3
    points = np.column_stack([np.zeros(3), 0.031 * np.cos(a), 0.031 * np.sin(a)])
    normals = -points / 0.031
    G = nc.grasp_matrix(points, normals, nc.ContactModel.HARD_FINGER, center=(0, 0, 0))
    J = nc.hand_jacobian([nc.contact_frame(n).T for n in normals])
    nu = np.array([0.01, -0.02, 0.03, 0.4, 0.5, -0.6])
    qdot = nc.joint_rates_for_twist(G, J, nu)
    assert np.allclose(J @ qdot, G.T @ nu, atol=1e-12)
    lam = nc.controllable_internal_force(G, J, nc.normal_squeeze(3))
    assert np.allclose(G @ lam, 0, atol=1e-12)
    assert lam[0] > 0  # still a push inward
    with pytest.raises(ValueError, match="nu"):
        nc.joint_rates_for_twist(G, J, np.zeros(5))


def test_manipulation_scenario_loads_and_bad_keys_are_errors(tmp_path):
    """manipulation.toml has the section; an unknown key and a bad task name what is wrong."""
    s = nc.load_scenario(SCENARIO_DIR / "manipulation.toml")
    assert s.manipulation["grasps"] == ["planned", "primary", "poorest"]
    assert s.manipulation["budget"] == 0.3
    assert len(s.manipulation["tasks"]) == 13
    bad = tmp_path / "bad.toml"
    bad.write_text("[manipulation]\nbudgett = 0.3\n")
    with pytest.raises(ValueError, match="manipulation.budgett: unknown key"):
        nc.load_scenario(bad)
    bad.write_text("[manipulation]\ntasks = [\"+q\"]\n")
    with pytest.raises(ValueError, match="no axis"):
        nc.load_scenario(bad)
    bad.write_text("[manipulation]\ngrasps = [\"best\"]\n")
    with pytest.raises(ValueError, match="unknown grasp"):
        nc.load_scenario(bad)


def test_bad_calls_are_clear_errors():
    """A non-World, a string for tasks, an unknown setting and an unknown grasp set."""
    with pytest.raises(TypeError, match="World"):
        nc.manipulate("world")
    world = nc.World(nc.Hand.nda())
    with pytest.raises(TypeError, match="list of task strings"):
        nc.manipulate(world, "+x")
    with pytest.raises(ValueError, match="unknown setting 'budjet'"):
        nc.manipulate(world, budjet=0.3)
    with pytest.raises(ValueError, match="budget"):
        nc.manipulate(world, budget=-1.0)
    with pytest.raises(ValueError, match="one_task_per_trial must be True or False"):
        nc.manipulate(world, one_task_per_trial=1)
    with pytest.raises(ValueError, match="grasp must be one of"):
        nc.run_manipulation_trial(nc.load_scenario(SCENARIO_DIR / "ideal.toml"), 0, grasp="best")


def test_held_ball_in_the_ideal_world_follows_a_commanded_translation():
    """Caught in the ideal world, with the ideal world's perfect sensing of the ball (the
    controller's law alone), the ball goes 5 mm down within 1 mm, still held."""
    scenario = nc.load_scenario(SCENARIO_DIR / "ideal.toml")
    result, man = nc.run_manipulation_trial(scenario, 0, tasks=["-z"], sensing="true")
    assert result.outcome == nc.Outcome.caught
    task = man["tasks"][0]
    assert task["held"] and task["success"]
    assert task["final_error"] < 1e-3
    assert man["log"]["achieved"][-1, 2] == pytest.approx(-0.005, abs=1e-3)


def test_the_controller_sees_the_hands_estimate_of_the_ball_not_the_simulators():
    """By default the controller steers by the hand's own estimate (joint encoders and which links
    touch): an estimate, off the true ball by a little while it is held; with sensing="true" it is
    the simulator's ball itself, and the two runs' balls move differently."""
    scenario = nc.load_scenario(SCENARIO_DIR / "ideal.toml")
    _, sensed = nc.run_manipulation_trial(scenario, 0, tasks=["-z"])
    _, exact = nc.run_manipulation_trial(scenario, 0, tasks=["-z"], sensing="true")
    assert scenario.manipulation["sensing"] == "kinematic"
    assert 0 < sensed["estimate_error"] < 3e-3 and 0 < sensed["estimate_error_deg"] < 10
    assert exact["estimate_error"] == 0 and exact["estimate_error_deg"] == pytest.approx(0, abs=1e-9)
    np.testing.assert_allclose(exact["log"]["estimated"], exact["log"]["achieved"], rtol=0, atol=1e-12)
    off = np.linalg.norm(sensed["log"]["estimated"][:, :3] - sensed["log"]["achieved"][:, :3], axis=1)
    assert off.max() > 1e-5
    assert not np.array_equal(sensed["log"]["achieved"], exact["log"]["achieved"])


def test_bad_sensing_and_ball_guess_are_clear_errors(tmp_path):
    """An unknown sensing value names the key; a ball guess must be 3 finite numbers."""
    bad = tmp_path / "bad.toml"
    bad.write_text('[manipulation]\nsensing = "vision"\n')
    with pytest.raises(ValueError, match="manipulation.sensing: unknown sensing"):
        nc.load_scenario(bad)
    world = nc.World(nc.Hand.nda())
    with pytest.raises(ValueError, match="unknown sensing"):
        nc.manipulate(world, sensing="vision")
    with pytest.raises(ValueError, match="ball_guess must be 3 numbers"):
        nc.manipulate(world, ball_guess=[0.07, 0.0])
    with pytest.raises(ValueError, match="ball_guess contains NaN"):
        nc.manipulate(world, ball_guess=[0.07, np.nan, 0.0])


def test_after_a_lost_ball_the_remaining_tasks_are_not_run():
    """Seed 1 of manipulation.toml drops the ball during its sequence of 13 tasks: the tasks after
    the one that lost it are not attempted, their measures undefined, and the log ends there."""
    scenario = nc.load_scenario(SCENARIO_DIR / "manipulation.toml")
    result, man = nc.run_manipulation_trial(scenario, 1)
    assert result.outcome == nc.Outcome.caught
    tasks = man["tasks"]
    assert len(tasks) == 13
    lost = next(i for i, t in enumerate(tasks) if not t["held"])
    assert all(t["attempted"] for t in tasks[:lost + 1])
    rest = tasks[lost + 1:]
    assert rest and not any(t["attempted"] or t["success"] for t in rest)
    assert all(np.isnan(t["tracking_error"]) and np.isnan(t["final_error"]) for t in rest)
    assert man["log"]["task"].max() == lost  # no tick of a task not run


def test_poorer_grasp_sets_have_lower_sigma():
    """The primary grasps are no better than the planned ones, the poorest no better than those."""
    from ndacatch.catching.manipulation import grasp_plan  # noqa: PLC0415

    scenario = nc.load_scenario(SCENARIO_DIR / "ideal.toml")
    sig = {g: np.array([c.sigma for c in grasp_plan(scenario, g).candidates]) for g in ("planned", "primary", "poorest")}
    ok = np.isfinite(sig["planned"]) & np.isfinite(sig["primary"]) & np.isfinite(sig["poorest"])
    assert ok.sum() >= 15
    assert np.all(sig["primary"][ok] <= sig["planned"][ok] * (1 + 1e-9))
    assert np.all(sig["poorest"][ok] <= sig["primary"][ok] * (1 + 1e-9))
    assert np.median(sig["poorest"][ok]) < 0.8 * np.median(sig["planned"][ok])


def test_catch_manipulate_writes_the_pose_picture(tmp_path, capsys):
    """`ndacatch catch --manipulate` prints the tasks and writes trial.json and manipulation.png."""
    from ndacatch.cli.commands import main  # noqa: PLC0415

    out = tmp_path / "catch"
    assert main(["catch", "--manipulate", "--scenario", str(SCENARIO_DIR / "ideal.toml"), "--seed", "0",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "tasks done:" in printed and "+x" in printed
    d = json.loads((out / "trial.json").read_text())
    assert d["manipulation"]["grasp"] == "planned" and len(d["manipulation"]["tasks"]) == 13
    assert (out / "manipulation.png").stat().st_size > 10_000


def test_manipulation_campaign_records_and_summary(tmp_path):
    """A campaign with --manipulate: each caught record has the manipulation dict, the grasp sets
    rotate, and the summary has the manipulation section."""
    from ndacatch.cli.commands import main  # noqa: PLC0415

    out = tmp_path / "camp"
    assert main(["campaign", "--scenario", str(SCENARIO_DIR / "ideal.toml"), "--trials", "3", "--out", str(out),
                 "--manipulate", "--quiet"]) == 0
    recs = [json.loads(line) for line in (out / "trials.jsonl").read_text().splitlines()]
    assert [r["grasp"] for r in sorted(recs, key=lambda r: r["trial"])] == ["planned"] * 3  # ideal.toml: one set
    for r in recs:
        assert r["outcome"] == "caught"
        assert {"success", "task_time", "sigma_achieved"} <= set(r["manipulation"])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["manipulation"]["trials"] == 3
    assert len(summary["manipulation"]["by_sigma_quartile"]) == 4


def test_sigma_figure_is_drawn_from_records(tmp_path):
    """ndacatch report's manipulation.png: drawn for records with manipulation dicts, else none."""
    from ndacatch.cli.manipulate import plot_campaign  # noqa: PLC0415

    recs = [_record(s, float(s > 0.5), g) for s, g in zip(np.linspace(0.1, 0.9, 9), ["planned", "primary", "poorest"] * 3)]
    path = plot_campaign(tmp_path, recs)
    assert path.stat().st_size > 10_000
    assert plot_campaign(tmp_path / "none", [{"outcome": "missed"}]) is None


def test_quartile_bins_put_every_value_in_one_quarter():
    """0..99 fall 25 to a quarter; a value on an inner edge goes to the quarter above it."""
    from ndacatch.catching.manipulation import quartile_bins

    bins, edges = quartile_bins(np.arange(100.0))
    assert np.bincount(bins).tolist() == [25, 25, 25, 25]
    assert edges.tolist() == [0.0, 24.75, 49.5, 74.25, 99.0]
    assert quartile_bins(np.arange(5.0))[0].tolist() == [0, 1, 2, 3, 3]
