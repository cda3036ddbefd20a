#!/usr/bin/env bash
# Scale and memory (issue 18, item 5): `lune triangulate` and `lune graph KIND` for every
# proximity graph of the method table on one point file, each in a fresh process under
# `/usr/bin/time -v`, beside spade's bulk load (peerbench's harness) on the same points.
#
#   benches/perf/scale-memory.sh FILE.bin THREADS [KIND...]
#
# FILE.bin: peerbench's binary f64 pairs (`peerbench gen uniform 10000000 FILE.bin`); lune
# reads the same bytes as a binary PLY written next to it (FILE.ply: the header, then the
# pairs), so that neither side holds a text copy of the input. Prints one tab-separated line
# per run: what, triangulate_s, graph_s (lune: --stats; spade: its in-process seconds),
# wall seconds, peak RSS in MB and in bytes per input point, and the load average.
# Default KINDs: every graph of `lune graph --help` (delaunay gabriel rng beta=1.5
# beta-circle=1.5 nng emst urquhart sig nn-crust conservative-crust crust). Check `free -g`
# first: at 10^7 points the crust holds a second triangulation of about 3·10^7 sites.
# PB (peerbench binary, default $PEERBENCH_DIR/target/release/peerbench) and LUNE_BIN
# (default this checkout's target/release/lune) are read from the environment.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:?usage: scale-memory.sh FILE.bin THREADS [KIND...]}
threads=${2:?usage: scale-memory.sh FILE.bin THREADS [KIND...]}
shift 2
kinds=("$@")
((${#kinds[@]})) || kinds=(delaunay gabriel rng beta=1.5 beta-circle=1.5 nng emst urquhart sig nn-crust conservative-crust crust)
W=${PEERBENCH_DIR:-${TMPDIR:-/tmp}/lune-peerbench}
PB=${PB:-$W/target/release/peerbench}
LUNE_BIN=${LUNE_BIN:-$here/../../target/release/lune}
n=$(($(stat -c %s "$bin") / 16))
ply=${bin%.bin}.ply
if [[ ! -f $ply ]]; then
    printf 'ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\nproperty double y\nend_header\n' "$n" > "$ply"
    cat "$bin" >> "$ply"
fi
load() { uptime | sed 's/.*load average: //; s/,//g' | awk '{print $1}'; }
measure() { # what, then the command; its stdout and stderr go to $log
    local what=$1 log
    shift
    log=$(mktemp)
    /usr/bin/time -v "$@" > "$log.out" 2> "$log" || echo "scale-memory: $what failed (see $log)" >&2
    python3 - "$what" "$n" "$log" "$log.out" "$(load)" <<'PY'
import json, re, sys
what, n, log, out, load = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
err = open(log).read()
tri = graph = "NA"
for line in err.splitlines():
    if line.startswith("{"):
        try:
            d = json.loads(line)
        except ValueError:
            continue
        tri, graph = d.get("triangulate_s", tri), d.get("graph_s", graph)
for line in open(out).read().splitlines():   # peerbench: PEER N SECONDS ...
    f = line.split()
    if len(f) >= 3 and f[1] == str(n):
        tri = f[2]
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", err).group(1))
m = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", err)
wall = (int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))) if m else float("nan")
print(f"{what}\t{tri}\t{graph}\t{wall:.2f}\t{rss / 1024:.0f}\t{rss * 1024 / n:.0f}\t{load}")
PY
    rm -f "$log" "$log.out"
}
printf 'what\ttriangulate_s\tgraph_s\twall_s\tpeak_MB\tbytes_per_point\tload\n'
measure "spade (bulk load, 1 thread)" "$PB" run spade "$bin"
measure "lune triangulate ($threads threads)" "$LUNE_BIN" triangulate --algo dc --format none --stats --threads "$threads" "$ply"
for k in "${kinds[@]}"; do
    measure "lune graph $k ($threads threads)" "$LUNE_BIN" graph "$k" --format none --stats --threads "$threads" "$ply"
done
