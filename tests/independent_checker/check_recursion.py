#!/usr/bin/env python3
"""An independent checker of pbound's proof logs: the recursion's (rules chain.*, skew.*,
lti.*) and the tight chain logs (tight.*), written from docs/proof-format.md and
docs/tight-bounds.md alone, with its own enclosures of U^(j) (leaf_enclosure.py).
Usage: check_recursion.py [--split widest|smear] LOG...
(--split: how a tight leaf's box is bisected where this checker's enclosure does not fit in the
claim: the widest side, the default, or the largest |dU/dw_i| width_i.)
Exit 0 every log accepted, 1 a fact fails (its id printed), 2 a file is not a proof log,
3 a log uses a rule this checker does not implement (tight.skew.*), 4 a tight log whose facts
all hold except leaves this checker could not confirm within its cap (neither accepted nor
rejected; the first such leaf printed)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.setrecursionlimit(10000)

from checker import check_log, Unsupported  # noqa: E402
from leaf_enclosure import SPLITS  # noqa: E402
import rules_tight  # noqa: E402

# The exit code of several logs is the worst: 2 (unreadable) > 1 (rejected) > 3 (not checked)
# > 4 (undecided) > 0.
PRECEDENCE = [0, 4, 3, 1, 2]


def main(argv):
    if len(argv) < 2:
        print("usage: check_recursion.py LOG...", file=sys.stderr)
        return 2
    paths = argv[1:]
    if paths[:1] == ["--split"] and len(paths) >= 2:
        if paths[1] not in SPLITS:
            print(f"check_recursion: error: --split takes {' or '.join(SPLITS)}", file=sys.stderr)
            return 2
        rules_tight.SPLIT[0] = paths[1]
        paths = paths[2:]
    worst = 0
    for path in paths:
        try:
            code, fid, msg = check_log(path)
        except Unsupported as e:
            print(f"{path}: NOT CHECKED: {e}", file=sys.stderr)
            worst = max((worst, 3), key=PRECEDENCE.index)
            continue
        if code == 0:
            print(f"{path}: {msg}")
        elif code == 1:
            print(f"{path}: FAILED at {fid}: {msg}")
        elif code == 4:
            print(f"{path}: UNDECIDED at {fid}: {msg}")
        else:
            print(f"check_recursion: error: {path}: {msg}", file=sys.stderr)
        worst = max((worst, code), key=PRECEDENCE.index)
    return worst


if __name__ == "__main__":
    sys.exit(main(sys.argv))
