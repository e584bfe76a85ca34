#!/bin/sh
# Load balance and speed-up of the branch-and-bound across MPI ranks, against `--shard`, on the
# n = 4, p = 2 row of benchmarks/tight_scaling.sh (hermite C^3 saturations, R_j = 1, the
# recursion's lambda), all in one run so that the figures share the machine's load:
#  * boxes evaluated per worker, max / mean, at N = 4: four shards (--shard K/4, one after the
#    other, one thread each; a shard's boxes include its warm-up over the whole domain) and
#    mpirun -np 4 (PBOUND_MPI_STATS; oversubscribed when the machine has fewer cores);
#  * wall seconds and boxes of one process with 1 and 2 threads, and of mpirun -np 1 and -np 2.
# A box budget (not a time limit) keeps the work the same in every run.
# Usage: benchmarks/mpi_balance.sh [build/pbound] [gap] [max boxes per order]
PBOUND=${1:-build/pbound}
GAP=${2:-0.03}
BOXES=${3:-400000}
MPIRUN="mpirun --oversubscribe --quiet"
[ "$(id -u)" -eq 0 ] && MPIRUN="$MPIRUN --allow-run-as-root"
DIR=$(mktemp -d)
cat > "$DIR/spec.json" <<SPEC
{"system": {"type": "integrator_chain", "n": 4}, "p": 2, "R": ["1", "1", "1"],
 "saturation": {"type": "hermite", "p": 3, "sigma_max": "2", "L": "1", "S": "2", "alpha": "1"}}
SPEC
ARGS="certify $DIR/spec.json --tight --json --quiet --gap $GAP --max-boxes $BOXES --max-seconds 3000"
boxes() { python3 -c "import json,sys; print(sum(b.get('boxes', 0) for b in json.load(open(sys.argv[1]))['bounds']))" "$1"; }
brackets() { python3 -c "import json,sys; print('; '.join(str(b.get('lower_float'))+' .. '+str(b.get('upper_float')) for b in json.load(open(sys.argv[1]))['bounds']))" "$1"; }
wall() { # wall seconds of a command; its stdout goes to $DIR/out.json, stderr to $DIR/err
  s=$(date +%s.%N); "$@" > "$DIR/out.json" 2> "$DIR/err"; e=$(date +%s.%N)
  python3 -c "print(f'{$e - $s:.2f}')"
}
echo "machine: $(nproc) cores, load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "spec: n = 4, p = 2 (benchmarks/tight_scaling.sh), gap $GAP, at most $BOXES boxes per order"
echo
echo "| run | wall s | boxes | boxes per worker | max / mean | brackets (U', U'') |"
echo "|---|---|---|---|---|---|"
list=""
for K in 1 2 3 4; do
  t=$(wall "$PBOUND" $ARGS --threads 1 --shard "$K/4")
  list="$list $(boxes "$DIR/out.json")"
  eval "shard_t_$K=$t"
done
ratio=$(python3 -c "b=[int(x) for x in '$list'.split()]; print(f'{max(b)/(sum(b)/len(b)):.3f}')")
sum=$(python3 -c "print(sum(int(x) for x in '$list'.split()))")
echo "| 4 shards, 1 thread each (wall: sum / max) | $(python3 -c "t=[$shard_t_1,$shard_t_2,$shard_t_3,$shard_t_4]; print(f'{sum(t):.2f} / {max(t):.2f}')") | $sum |$list | $ratio | per slab |"
for N in 4 2 1; do
  t=$(wall env PBOUND_MPI_STATS=1 $MPIRUN -np "$N" "$PBOUND" $ARGS --threads 1)
  per=$(sed -n 's/.*boxes evaluated per rank: \([0-9 ]*\) (max\/mean \([0-9.]*\)).*/\1|\2/p' "$DIR/err")
  [ -n "$per" ] || per="-|-"
  echo "| mpirun -np $N | $t | $(boxes "$DIR/out.json") | ${per%|*} | ${per#*|} | $(brackets "$DIR/out.json") |"
done
for T in 1 2; do
  t=$(wall "$PBOUND" $ARGS --threads "$T")
  echo "| one process, $T thread(s) | $t | $(boxes "$DIR/out.json") | - | - | $(brackets "$DIR/out.json") |"
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$DIR"
