#!/usr/bin/env bash
# The side by side of issue 18: lune's divide and conquer on 1 and 2 threads beside the
# single-threaded peers of peerbench, on the same points, the runs of one repetition
# interleaved (delaunator, spade, CGAL, lune 1 thread, lune 2 threads, then again), so that
# the load of a shared machine falls on every column alike.
#
#   benches/perf/side-by-side.sh RUNS DATA...      e.g.  3 uniform_1e6 normal_1e6 circle_1e6
#
# DATA: peerbench's names (uniform_1e5 uniform_1e6 normal_1e6 curve_1e6 grid_1000 circle_1e5
# uniform_4e6) and KIND_NeK for any other size (circle_1e6, uniform_1e7: `peerbench gen KIND
# N`, the same seed). The commands are peerbench's (../shared/peerbench/run.sh): `peerbench
# run PEER FILE.bin` and `cgal_bench FILE.bin` (triangulation seconds, in process, wall),
# `lune triangulate --algo dc --format none --stats FILE.txt --threads N` (triangulate_s).
# Writes under $PEERBENCH_DIR (default ${TMPDIR:-/tmp}/lune-peerbench) like run.sh; prints
# one tab-separated line per data set: medians, ratios to the fastest peer, the parallel
# efficiency t1 / (2 t2), and `uptime`'s load average before and after. PEERS (default
# delaunator,spade,cgal) and LUNE_BIN (default this checkout's target/release/lune) are
# read from the environment. A peer that takes longer than TIMEOUT seconds (default 300)
# is reported as NA.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
peerbench=${PEERBENCH_SRC:-$here/../../../shared/peerbench}
LUNE_BIN=${LUNE_BIN:-$here/../../target/release/lune}
PEERS=${PEERS:-delaunator,spade,cgal}
TIMEOUT=${TIMEOUT:-300}
RUNS=${1:?usage: side-by-side.sh RUNS DATA...}
shift
W=${PEERBENCH_DIR:-${TMPDIR:-/tmp}/lune-peerbench}
mkdir -p "$W/data"
CARGO_TARGET_DIR="$W/target" cargo build --release -q --manifest-path "$peerbench/Cargo.toml"
PB="$W/target/release/peerbench"
CGAL_BIN="$W/target/cgal_bench"
if [[ ,$PEERS, == *,cgal,* && ! -x $CGAL_BIN && -d /usr/include/CGAL ]]; then
    g++ -O3 -DNDEBUG -o "$CGAL_BIN" "$peerbench/peers/cgal_bench.cpp" -lgmp -lmpfr
fi

spec() { # name -> "KIND N"
    case $1 in
        grid_1000) echo "grid 1000" ;;
        normal_*) echo "normal $(awk -v s="${1#normal_}" 'BEGIN{printf "%d", s + 0}')" ;;
        *_*) echo "${1%%_*} $(awk -v s="${1#*_}" 'BEGIN{printf "%d", s + 0}')" ;;
        *) return 1 ;;
    esac
}
median() { sort -g | awk '{a[NR]=$1} END{if(NR==0){print "NA"} else if(NR%2){print a[(NR+1)/2]} else {print (a[NR/2]+a[NR/2+1])/2}}'; }
lune_s() { # threads file -> triangulate_s
    timeout "$TIMEOUT" "$LUNE_BIN" triangulate --algo dc --format none --stats "$2" --threads "$1" 2>&1 >/dev/null |
        python3 -c 'import json,sys
for l in sys.stdin:
    l = l.strip()
    if l.startswith("{"): print(json.loads(l)["triangulate_s"]); break'
}
peer_s() { # peer file -> seconds (NA on timeout or failure)
    local out
    case $1 in
        cgal) [[ -x $CGAL_BIN ]] || { echo NA; return; }; out=$(timeout "$TIMEOUT" "$CGAL_BIN" "$2" 2>/dev/null) || true ;;
        *) out=$(timeout "$TIMEOUT" "$PB" run "$1" "$2" 2>/dev/null) || true ;;
    esac
    awk '{print $3}' <<< "${out:-NA NA NA}"
}

IFS=, read -ra peers <<< "$PEERS"
printf 'data\tn\truns'
for p in "${peers[@]}"; do printf '\t%s' "$p"; done
printf '\tlune_1t\tlune_2t\t1t/best\t2t/best\tefficiency\tload_before\tload_after\n'
for d in "$@"; do
    s=$(spec "$d") || { echo "side-by-side: unknown data set $d" >&2; exit 2; }
    bin="$W/data/$d.bin" txt="$W/data/$d.txt"
    [[ -f $bin ]] || "$PB" gen $s "$bin" >&2
    [[ -f $txt ]] || python3 - "$bin" "$txt" <<'PY'
import struct, sys
data = open(sys.argv[1], 'rb').read()
with open(sys.argv[2], 'w') as f:
    for x, y in struct.iter_unpack('<dd', data):
        f.write('%r %r\n' % (x, y))
PY
    before=$(uptime | sed 's/.*load average: //; s/,//g' | awk '{print $1}')
    declare -A col=()
    for r in $(seq "$RUNS"); do
        for p in "${peers[@]}"; do col[$p]+="$(peer_s "$p" "$bin") "; done
        col[l1]+="$(lune_s 1 "$txt") "
        col[l2]+="$(lune_s 2 "$txt") "
    done
    after=$(uptime | sed 's/.*load average: //; s/,//g' | awk '{print $1}')
    med() { { tr ' ' '\n' <<< "${col[$1]}" | grep -v '^NA$' | grep . || true; } | median; }
    best=NA
    printf '%s\t%s\t%s' "$d" "$(($(stat -c %s "$bin") / 16))" "$RUNS"
    for p in "${peers[@]}"; do
        m=$(med "$p")
        printf '\t%s' "$m"
        if [[ $m != NA ]] && { [[ $best == NA ]] || awk -v a="$m" -v b="$best" 'BEGIN{exit !(a < b)}'; }; then
            best=$m
        fi
    done
    l1=$(med l1) l2=$(med l2)
    awk -v a="$l1" -v b="$l2" -v best="$best" -v lb="$before" -v la="$after" 'BEGIN{
        r = (best == "NA") ? "NA" : sprintf("%.3f", a / best)
        q = (best == "NA") ? "NA" : sprintf("%.3f", b / best)
        printf "\t%s\t%s\t%s\t%s\t%.0f%%\t%s\t%s\n", a, b, r, q, 100 * a / (2 * b), lb, la }'
    echo "  raw ($d):$(for k in "${peers[@]}" l1 l2; do printf ' %s=[%s]' "$k" "${col[$k]% }"; done)" >&2
    unset col
done
