#!/bin/sh
# Scaling of `pbound certify --tight` (1% gap): chains with hermite C^(p+1) saturations
# (sigma_max = 2, L = 1, S = 2, alpha = 1), R_j = 1, default mu^max, at the recursion's
# smallest lambda. One order smoother than needed, so that F_p is C^1 (with C^p saturations F_p
# has kinks; benchmarks/tight_targets.sh has that case). Prints one Markdown row per (n, p):
# wall seconds, boxes over all orders, peak resident memory, the verdict and each order's gap.
# Usage: benchmarks/tight_scaling.sh [build/pbound] [time limit per order, s] [largest n]
PBOUND=${1:-build/pbound}
LIMIT=${2:-60}
NMAX=${3:-6}
DIR=$(mktemp -d)
echo "| n | p | seconds | boxes | peak MiB | status | gaps |"
echo "|---|---|---|---|---|---|---|"
n=2
while [ "$n" -le "$NMAX" ]; do
  for p in 1 2 3; do
    R=$(python3 -c "print(','.join(['\"1\"']*($p+1)))")
    cat > "$DIR/spec.json" <<SPEC
{"system": {"type": "integrator_chain", "n": $n}, "p": $p, "R": [$R],
 "saturation": {"type": "hermite", "p": $((p + 1)), "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}}
SPEC
    /usr/bin/time -f "%e %M" -o "$DIR/time" "$PBOUND" certify "$DIR/spec.json" --tight --json --quiet --time-limit "$LIMIT" \
      --max-seconds $((LIMIT * (p + 1) + 120)) > "$DIR/out.json" 2>"$DIR/err"
    [ -s "$DIR/out.json" ] || { echo "| $n | $p | - | - | - | $(head -c 200 "$DIR/err") | - |"; continue; }
    python3 - "$DIR" $n $p <<'PY'
import json, sys
d, n, p = sys.argv[1], sys.argv[2], sys.argv[3]
secs, kb = open(d + "/time").read().split()[:2]
j = json.load(open(d + "/out.json"))
boxes = sum(b.get("boxes", 0) for b in j["bounds"])
gaps = ", ".join(f"{b['gap']:.4g}" if isinstance(b.get("gap"), (int, float)) else str(b.get("gap", "-")) for b in j["bounds"])
print(f"| {n} | {p} | {secs} | {boxes} | {int(kb)/1024:.0f} | {j['tight']['status']} | {gaps} |")
PY
  done
  n=$((n + 1))
done
rm -rf "$DIR"
