#!/usr/bin/env python3
"""An independent checker of pbound's proof logs: the recursion's (rules chain.*, skew.*,
lti.*) and the tight logs of chains (tight.*) and of skew-symmetric systems (tight.skew.*, any q,
with or without a metric), written from docs/proof-format.md and docs/tight-bounds.md alone,
with its own enclosures of U^(j) (leaf_enclosure.py, skew_enclosure.py).
Usage: check_recursion.py [--split widest|smear] [--max-seconds S] LOG...
(--split: how a tight leaf's box is bisected where this checker's enclosure does not fit in the
claim: the widest side, the default, or the largest |dU/dw_i| width_i. --max-seconds: the wall
time the whole check may take, none by default; when it runs out, one line says so, exit 2.)
Every file is read before any is checked. When several logs are given and one of them names a
shard, each is checked alone and then they must combine (shards.py): the combined bound of each
order is printed ("combined: ..." as pbound check prints it, then its exact ends), or
"FAILED: the shards do not combine: ...".
Exit 0 every log accepted (and the shards combine), 1 a fact fails (its id printed) or the shards
do not combine, 2 a file is not a proof log (only that error printed), 3 a log uses a rule this
checker does not implement (none today), 4 a tight log whose facts all hold except leaves this
checker could not confirm within its cap (neither accepted nor rejected; the first such leaf
printed)."""
import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.setrecursionlimit(10000)

from checker import check_log, read_log, Unsupported  # noqa: E402
from form import NotAProofLog  # noqa: E402
from leaf_enclosure import SPLITS  # noqa: E402
import rules_tight  # noqa: E402
import shards  # noqa: E402

# The exit code of several logs is the worst: 2 (unreadable) > 1 (rejected) > 3 (not checked)
# > 4 (undecided) > 0.
PRECEDENCE = [0, 4, 3, 1, 2]


def worse(a, b):
    return max((a, b), key=PRECEDENCE.index)


class OutOfTime(BaseException):  # not an Exception: no handler of the checks may take it
    pass


def out_of_time(signum, frame):
    raise OutOfTime()


def main(argv):
    try:
        try:
            return run(argv)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
    except OutOfTime:
        sys.stdout.flush()
        print("check_recursion: error: the time budget (--max-seconds) ran out before the check "
              "ended: no verdict", file=sys.stderr)
        return 2


def run(argv):
    if len(argv) < 2:
        print("usage: check_recursion.py LOG...", file=sys.stderr)
        return 2
    paths = argv[1:]
    while paths[:1] in (["--split"], ["--max-seconds"]) and len(paths) >= 2:
        option, value = paths[0], paths[1]
        paths = paths[2:]
        if option == "--split":
            if value not in SPLITS:
                print(f"check_recursion: error: --split takes {' or '.join(SPLITS)}", file=sys.stderr)
                return 2
            rules_tight.SPLIT[0] = value
            continue
        try:
            seconds = float(value)
        except ValueError:
            seconds = -1.0
        if not 0 < seconds < 1e9:  # NaN fails too
            print("check_recursion: error: --max-seconds takes a positive number of seconds", file=sys.stderr)
            return 2
        signal.signal(signal.SIGALRM, out_of_time)
        signal.setitimer(signal.ITIMER_REAL, seconds)
    if not paths:
        print("usage: check_recursion.py LOG...", file=sys.stderr)
        return 2
    # Every file is read before any is checked: the first that is not a proof log is the only
    # error printed.
    read = []
    for path in paths:
        try:
            read.append(read_log(path))
        except NotAProofLog as e:
            print(f"check_recursion: error: {path}: {e}", file=sys.stderr)
            return 2
    worst = 0
    checked = []  # (path, code, context) of the logs checked
    for path, lines in zip(paths, read):
        stats = {}
        try:
            code, fid, msg = check_log(path, stats, lines)
        except Unsupported as e:
            print(f"{path}: NOT CHECKED: {e}", file=sys.stderr)
            worst = worse(worst, 3)
            continue
        ctx = stats.get("context")
        if code in (0, 4) and ctx is not None and shards.names_a_shard(ctx):
            k, n = shards._shard(ctx)
            msg += f"; shard {k} of {n}: these bounds hold on its slab only"
        if code == 0:
            print(f"{path}: {msg}")
        elif code == 1:
            print(f"{path}: FAILED at {fid}: {msg}")
        elif code == 4:
            print(f"{path}: UNDECIDED at {fid}: {msg}")
        else:
            print(f"check_recursion: error: {path}: {msg}", file=sys.stderr)
        worst = worse(worst, code)
        checked.append((path, code, ctx))
    # The shards combine only if every log was checked and none fails at a fact (as pbound check,
    # which then does not try the combination).
    if len(paths) >= 2 and worst in (0, 4) and \
            any(shards.names_a_shard(ctx) for _, _, ctx in checked):
        try:
            result = shards.combine([(path, ctx) for path, _, ctx in checked])
        except shards.DoNotCombine as e:
            print(f"FAILED: the shards do not combine: {e}")
            return 1
        if worst == 0:
            for line in shards.combined_lines(result):
                print(line)
        else:
            print("the shards tile the domain, but their bounds rest on leaves this checker did "
                  "not confirm: no combined bound")
    return worst


if __name__ == "__main__":
    sys.exit(main(sys.argv))
