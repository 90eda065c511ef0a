"""A small campaign on a local Dask cluster: 20 throws of the paper scenario.

    .venv/bin/python examples/dask_campaign.py [--trials 20] [--out out/dask_campaign]

Starts a cluster of two single-threaded worker processes bound to 127.0.0.1 (dashboard
off), runs the campaign on it through its scheduler address (what `ndacatch campaign
--scheduler tcp://host:8786` does for a remote cluster), and prints the success rate. The
records are the ones a local run with the same seed writes. Dask comes with the `dask` extra
(`.venv/bin/pip install distributed`; the test extra has it).
"""

import argparse

from distributed import LocalCluster

from ndacatch import campaign


def main() -> None:
    """Start the cluster, run the campaign on it, print its summary."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--out", default="out/dask_campaign")
    args = ap.parse_args()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        summary = campaign.run_campaign(None, args.trials, 0, args.out, scheduler=cluster.scheduler_address,
                                        progress=False)
    print(campaign.format_summary(summary))
    print(f"success rate: {summary['caught']}/{summary['trials']} = {100 * summary['success_rate']:.1f} %")


if __name__ == "__main__":  # the workers are new processes: they must not run this again
    main()
