"""The records of a campaign on disk: one JSON line per trial in trials.jsonl, summary.json.

Each record is appended as its trial finishes, flushed and fsync'ed, so a crash or a kill
loses no finished trial; a line cut by a kill is ignored on reading and cut off before the
next append, so a rerun into the same directory resumes where the last one stopped.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

RECORDS = "trials.jsonl"
SUMMARY = "summary.json"


def record_mode(record: dict) -> str:
    """The mode a record was run in; records without one are paper-mode trials."""
    return record.get("mode", "paper")


def read_records(out_dir) -> list[dict]:
    """The complete records of a campaign directory (a line cut by a kill is ignored)."""
    path = Path(out_dir) / RECORDS
    if not path.exists():
        return []
    records = []
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue  # the partial last line of a killed run
    return records


def repair(path: Path) -> None:
    """Cut a partial last line (a kill during a write) so appends start on a fresh line."""
    if not path.exists() or path.stat().st_size == 0:
        return
    data = path.read_bytes()
    if not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])


class RecordWriter:
    """Appends records to a trials.jsonl, each one on disk (fsync'ed) before the next."""

    def __init__(self, path: Path):
        """Open `path` for appending."""
        self.fh = open(path, "a", encoding="utf-8")

    def write(self, rec: dict) -> None:
        """Append one record as a sorted-key JSON line and make it durable."""
        self.fh.write(json.dumps(rec, sort_keys=True) + "\n")
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        """Close the file."""
        self.fh.close()
