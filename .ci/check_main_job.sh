#!/usr/bin/env bash
# check_main_job.sh LOG DIR: the main job printed its summary (scenario,
# outcome, sigma) and every file its "wrote" line names exists in DIR, non-empty.
set -euo pipefail
log="$1" dir="$2"
fail() { echo "ci: main job: $*" >&2; exit 1; }
for line in '^scenario ' '^outcome: ' '^sigma planned ' '^wrote '; do
  grep -q "$line" "$log" || fail "no line matching '$line' in its output"
done
files=$(grep '^wrote ' "$log" | tail -1 | sed 's/^wrote //; s/,/ /g')
[[ -n "$files" ]] || fail "its 'wrote' line names no file"
for f in $files; do
  [[ "$f" == "$dir"/* ]] || fail "wrote $f outside $dir"
  [[ -s "$f" ]] || fail "says it wrote $f, which is missing or empty"
done
[[ -s "$dir/trial.json" ]] || fail "no $dir/trial.json"
echo "ci: main job printed its summary and wrote: $files"
