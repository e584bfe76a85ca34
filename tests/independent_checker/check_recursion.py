#!/usr/bin/env python3
"""An independent checker of pbound's recursion proof logs (rules chain.*, skew.*, lti.*),
written from docs/proof-format.md alone. Usage: check_recursion.py LOG...
Exit 0 every log accepted, 1 a fact fails (its id printed), 2 a file is not a proof log,
3 a log uses a rule this checker does not implement (tight.*)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.setrecursionlimit(10000)

from checker import check_log, Unsupported  # noqa: E402


def main(argv):
    if len(argv) < 2:
        print("usage: check_recursion.py LOG...", file=sys.stderr)
        return 2
    worst = 0
    for path in argv[1:]:
        try:
            code, fid, msg = check_log(path)
        except Unsupported as e:
            print(f"{path}: NOT CHECKED: {e}", file=sys.stderr)
            worst = max(worst, 3)
            continue
        if code == 0:
            print(f"{path}: {msg}")
        elif code == 1:
            print(f"{path}: FAILED at {fid}: {msg}")
        else:
            print(f"check_recursion: error: {path}: {msg}", file=sys.stderr)
        worst = max(worst, code) if worst != 3 else worst
    return worst


if __name__ == "__main__":
    sys.exit(main(sys.argv))
