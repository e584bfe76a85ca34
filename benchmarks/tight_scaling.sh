#!/bin/sh
# Scaling of `pbound certify --tight` (1% gap): chains with hermite C^(p+1) saturations
# (sigma_max = 2, L = 1, S = 2, alpha = 1), R_j = 1, default mu^max, at the recursion's
# smallest lambda. One order smoother than needed, so that F_p is C^1 and the mean-value form
# converges quadratically (with C^p saturations F_p has kinks, where it converges linearly). Prints one Markdown row per (n, p): wall seconds, boxes over all orders,
# peak resident memory. Usage: benchmarks/tight_scaling.sh [build/pbound] [time limit per order]
PBOUND=${1:-build/pbound}
LIMIT=${2:-120}
DIR=$(mktemp -d)
echo "| n | p | seconds | boxes | peak MiB | status | gaps |"
echo "|---|---|---|---|---|---|---|"
for n in 2 3 4 5; do
  for p in 1 2 3; do
    R=$(python3 -c "print(','.join(['\"1\"']*($p+1)))")
    cat > "$DIR/spec.json" <<SPEC
{"system": {"type": "integrator_chain", "n": $n}, "p": $p, "R": [$R],
 "saturation": {"type": "hermite", "p": $((p + 1)), "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}}
SPEC
    /usr/bin/time -f "%e %M" -o "$DIR/time" "$PBOUND" certify "$DIR/spec.json" --tight --json --time-limit "$LIMIT" --max-seconds $((LIMIT * (p + 1) + 120)) > "$DIR/out.json" 2>"$DIR/err"
    [ -s "$DIR/out.json" ] || { echo "| $n | $p | - | - | - | $(cat "$DIR/err") | - |"; continue; }
    python3 - "$DIR" $n $p <<'PY'
import json, sys
d, n, p = sys.argv[1], sys.argv[2], sys.argv[3]
secs, kb = open(d + "/time").read().split()[:2]
j = json.load(open(d + "/out.json"))
boxes = sum(b.get("boxes", 0) for b in j["bounds"])
gaps = ", ".join(b.get("gap", "-") for b in j["bounds"])
print(f"| {n} | {p} | {secs} | {boxes} | {int(kb)/1024:.0f} | {j['tight']['status']} | {gaps} |")
PY
  done
done
rm -rf "$DIR"
