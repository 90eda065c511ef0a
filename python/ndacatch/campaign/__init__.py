"""Campaigns: many throws of a scenario, their records and their statistics.

- `runner`: `run_campaign` and its executors (this process, local worker processes, Dask);
- `records`: trials.jsonl, one durable JSON line per finished trial, and resumption;
- `statistics`: Wilson intervals, the reach, the deviation table, summary.json;
- `report`: the text summary and the report figure.
"""

from ndacatch.campaign.records import RECORDS, SUMMARY, RecordWriter, read_records, record_mode
from ndacatch.campaign.report import format_summary, plot_report
from ndacatch.campaign.runner import run_campaign, trial_record
from ndacatch.campaign.statistics import deviation_table, reach95, summarize, wilson95, write_summary

__all__ = [
    "RECORDS",
    "SUMMARY",
    "RecordWriter",
    "deviation_table",
    "format_summary",
    "plot_report",
    "reach95",
    "read_records",
    "record_mode",
    "run_campaign",
    "summarize",
    "trial_record",
    "wilson95",
    "write_summary",
]
