#!/bin/sh
# The tight search's target cases, run by two binaries side by side (the same machine, one after
# the other per case), so that their ratio is measured in one run:
#   n = 4, p = 3 and n = 5, p = 2 (hermite C^(p+1), R_j = 1, the recursion's lambda) to 1%;
#   n = 6, p = 1 to 2%; n = 4, p = 3 with C^3 saturations (kinks in F_3) to 1%;
#   n = 4, p = 1 to 1% (boxes); the paper's triple integrator, both orders to 1%;
#   tune --tight, n = 4, p = 3, R = (1, 2, 5, 10), bracket 1%.
# Each run gets at most CAP seconds (--max-seconds): a run stopped there says so.
# Usage: benchmarks/tight_targets.sh NEW_BINARY [BASELINE_BINARY] [CAP seconds]
NEW=${1:-build/pbound}
OLD=$2
CAP=${3:-600}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DIR=$(mktemp -d)

chain_spec() {  # n p saturation-order R-list
  cat > "$DIR/$1_$2_$3.json" <<SPEC
{"system": {"type": "integrator_chain", "n": $1}, "p": $2, "R": [$4],
 "saturation": {"type": "hermite", "p": $3, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}}
SPEC
  echo "$DIR/$1_$2_$3.json"
}

# One run: label binary args...; prints "seconds peakMiB summary".
run() {
  bin=$1
  shift
  /usr/bin/time -f "%e %M" -o "$DIR/time" "$bin" "$@" --json --max-seconds "$CAP" > "$DIR/out.json" 2> "$DIR/err"
  python3 - "$DIR" <<'PY'
import json, sys
d = sys.argv[1]
secs, kb = open(d + "/time").read().strip().splitlines()[-1].split()[:2]  # after "Command exited with ..."
try:
    j = json.load(open(d + "/out.json"))
except Exception:
    err = open(d + "/err").read().strip().splitlines()
    print(f"{secs} s, {int(kb)/1024:.0f} MiB, no result ({err[-1][:100] if err else 'no output'})")
    sys.exit()
if "bounds" in j:  # certify
    boxes = sum(b.get("boxes", 0) for b in j["bounds"])
    gaps = ", ".join(f"{b['gap']:.3g}" if isinstance(b.get("gap"), (int, float)) else "-" for b in j["bounds"])
    print(f"{secs} s, {int(kb)/1024:.0f} MiB, {boxes} boxes, {j['tight']['status']}, gaps {gaps}")
else:  # tune
    g = j.get("lambda_float", j.get("beta_float"))
    stopped = " (stopped by --max-seconds)" if j.get("stopped_by_budget") else ""
    print(f"{secs} s, {int(kb)/1024:.0f} MiB, {j.get('status')}, lambda {g}, {j.get('steps')} steps{stopped}")
PY
}

row() {  # label args...
  label=$1
  shift
  new=$(run "$NEW" "$@")
  if [ -n "$OLD" ]; then old=$(run "$OLD" "$@"); else old="-"; fi
  echo "| $label | $new | $old |"
}

echo "| case | $NEW | ${OLD:--} |"
echo "|---|---|---|"
row "n = 4, p = 1, 1%" certify "$(chain_spec 4 1 2 '"1","1"')" --tight --time-limit 120
row "paper example, 1%" certify "$ROOT/examples/triple_integrator.json" --tight
row "n = 4, p = 3, 1%" certify "$(chain_spec 4 3 4 '"1","1","1","1"')" --tight --time-limit 120
row "n = 4, p = 3, C^3, 1%" certify "$(chain_spec 4 3 3 '"1","1","1","1"')" --tight --time-limit 120
row "n = 5, p = 2, 1%" certify "$(chain_spec 5 2 3 '"1","1","1"')" --tight --time-limit 150
row "n = 6, p = 1, 2%" certify "$(chain_spec 6 1 2 '"1","1"')" --tight --gap 0.02 --time-limit 300
row "tune n = 4, p = 3, R = (1, 2, 5, 10)" tune "$(chain_spec 4 3 3 '"1","2","5","10"')" --tight
rm -rf "$DIR"
