"""The runnable examples in examples/ run and print what they promise."""

import re
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run_example(name: str, *args: str, cwd=None) -> str:
    """Run examples/<name> in a fresh interpreter and return what it printed (it must succeed)."""
    r = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True, cwd=cwd,
                       timeout=600)
    assert r.returncode == 0, f"{name} failed:\n{r.stdout}\n{r.stderr}"
    return r.stdout


def test_analyze_grasp_prints_seed001s_analysis():
    out = run_example("analyze_grasp.py")
    assert "G (2 x 3):" in out and "J (hand) (3 x 2):" in out and "J_a (arm) (3 x 1):" in out
    assert "hand + object:" in out and "defective True" in out  # the fingers alone cannot move the object
    assert "arm + hand: defective False" in out and "condition (5.5) holds True" in out
    assert "manipulability (hand): sigma = 0," in out and "manipulability (arm + hand): sigma = 0.5," in out
    assert "Seed 001 conditions for the arm + hand system" in out


def test_dask_campaign_runs_20_throws_on_a_local_cluster(tmp_path):
    out = run_example("dask_campaign.py", "--out", str(tmp_path / "c"), cwd=tmp_path)
    m = re.search(r"success rate: (\d+)/20 = ([0-9.]+) %", out)
    assert m, out
    assert (tmp_path / "c" / "trials.jsonl").read_text().count("\n") == 20
    assert (tmp_path / "c" / "summary.json").is_file()
