#!/usr/bin/env python3
"""Compare two report.json files key by key (a refactor must not change a number).

Usage: compare_reports.py BEFORE/report.json AFTER/report.json [--ignore-new KEY ...]

Wall-clock fields (`seconds`, `total_training_s`) are skipped: they measure the machine, not the
result. Keys given with --ignore-new may appear in AFTER only (e.g. `kind`). Exit 0 when nothing
else differs, 1 otherwise, with one line per difference.
"""
import json
import sys

TIMING_KEYS = {"seconds", "total_training_s"}


def compare(a, b, path, new_keys, out):
    if type(a) is not type(b):
        out.append(f"{path}: type {type(a).__name__} -> {type(b).__name__}")
    elif isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k in TIMING_KEYS:
                continue
            if k not in a:
                if k not in new_keys:
                    out.append(f"{path}/{k}: only in after")
            elif k not in b:
                out.append(f"{path}/{k}: only in before")
            else:
                compare(a[k], b[k], f"{path}/{k}", new_keys, out)
    elif isinstance(a, list):
        if len(a) != len(b):
            out.append(f"{path}: length {len(a)} -> {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", new_keys, out)
    elif a != b:
        out.append(f"{path}: {str(a)[:60]!r} -> {str(b)[:60]!r}")


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    new_keys = set()
    if "--ignore-new" in argv:
        at = argv.index("--ignore-new")
        new_keys = set(argv[at + 1:])
        argv = argv[:at]
    with open(argv[1]) as f:
        before = json.load(f)
    with open(argv[2]) as f:
        after = json.load(f)
    out = []
    compare(before, after, "", new_keys, out)
    for line in out:
        print(line)
    print(f"{len(out)} differences (timing keys skipped: {', '.join(sorted(TIMING_KEYS))}; "
          f"new keys allowed: {', '.join(sorted(new_keys)) or 'none'})")
    return 0 if not out else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
