"""Helpers shared by the replay analysis scripts (scripts/*_reference.py, attention_stats.py,
shapes_failures.py, tj_collisions.py)."""
import argparse
import glob
import os
import sys


def parse_replay_args(doc, options=(), json_flag=False):
    """Parses `REPLAY_DIR` plus `options` (argparse `(flags, kwargs)` pairs) and, with
    `json_flag`, `--json`; returns (args, the sorted episode_*.jsonl files), exiting with a
    message when the directory holds none."""
    p = argparse.ArgumentParser(description=doc.split("\n")[0])
    p.add_argument("replays")
    for flags, kwargs in options:
        p.add_argument(*flags, **kwargs)
    if json_flag:
        p.add_argument("--json", action="store_true", help="one JSON object instead of text")
    args = p.parse_args()
    files = sorted(glob.glob(os.path.join(args.replays, "episode_*.jsonl")))
    if not files:
        sys.exit(f"no episode_*.jsonl in {args.replays}")
    return args, files
