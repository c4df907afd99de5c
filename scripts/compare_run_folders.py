#!/usr/bin/env python3
"""Compares two trees of run folders (what two builds wrote for the same commands): every file byte for
byte, except timing.json (wall times); manifest.json and summary.json as JSON without their provenance
(binary hash, commit, start time, command line, host, wall time), which differs between builds by design.
    python3 scripts/compare_run_folders.py BEFORE AFTER
Prints each file that differs or is missing on one side and a count; exits 1 if any differs, 2 on bad
input."""

import filecmp
import json
import os
import sys

PROVENANCE = {"binary_hash", "git_dirty", "git_commit", "vsgrasp_build_commit", "command_line", "command",
              "commit", "start_time", "host", "wall_s", "pid", "resumes", "merged_at"}


def without_provenance(value):
    if isinstance(value, dict):
        return {k: without_provenance(v) for k, v in value.items() if k not in PROVENANCE}
    if isinstance(value, list):
        return [without_provenance(v) for v in value]
    return value


def same(a, b):
    if os.path.basename(a) in ("manifest.json", "summary.json"):
        with open(a) as fa, open(b) as fb:
            return without_provenance(json.load(fa)) == without_provenance(json.load(fb))
    return filecmp.cmp(a, b, shallow=False)


def files(root):
    out = set()
    for folder, _, names in os.walk(root):
        for n in names:
            if n != "timing.json":
                out.add(os.path.relpath(os.path.join(folder, n), root))
    return out


def main():
    if len(sys.argv) != 3 or not all(os.path.isdir(d) for d in sys.argv[1:]):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        print("compare_run_folders: give two existing folders", file=sys.stderr)
        return 2
    before, after = sys.argv[1], sys.argv[2]
    a, b = files(before), files(after)
    differ = [f for f in sorted(a & b) if not same(os.path.join(before, f), os.path.join(after, f))]
    for f in differ:
        print("differs:", f)
    for f in sorted(a - b):
        print("only in", before + ":", f)
    for f in sorted(b - a):
        print("only in", after + ":", f)
    print(f"{len(a & b) - len(differ)} identical, {len(differ)} different, {len(a ^ b)} on one side only")
    return 1 if differ or a ^ b else 0


if __name__ == "__main__":
    sys.exit(main())
