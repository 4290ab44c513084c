#!/bin/sh
# Benchmark (not a test): the paper case's full default run (PDF, SVG, JSON,
# CSV), median wall time over repeated runs, against the equivalent
# Python/matplotlib script when python3-matplotlib is installed.
# usage: tests/bench/run.sh [BUILD_DIR]        (run from the project root)
# Also: the solve benchmark (BENCH_SOLVE) and a 100-case batch, see the end.
set -eu
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case=cases/lathe-paper.yaml
median() { sort -n | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
time_ms() { # command... -> median wall milliseconds over $RUNS runs
	for i in $(seq "${RUNS:-21}"); do
		s=$(date +%s%N); "$@" >/dev/null 2>&1; e=$(date +%s%N)
		echo $(( (e - s) / 1000 ))
	done | median | awk '{printf "%.1f", $1 / 1000}'
}
"$build/vibreport" -q -o "$tmp/warm" "$case" # warm the font cache
if command -v hyperfine >/dev/null; then
	hyperfine -N -w 3 -r 30 "$build/vibreport -q -o $tmp/h $case"
	/usr/bin/python3 -c "import matplotlib, scipy, yaml" 2>/dev/null &&
		hyperfine -N -w 1 -r 7 "/usr/bin/python3 tests/bench/lathe_matplotlib.py $case $tmp/hp"
fi
c=$(time_ms "$build/vibreport" -q -o "$tmp/c" "$case")
echo "vibreport full default run ($case): median $c ms"
if /usr/bin/python3 -c 'import matplotlib, scipy, yaml' 2>/dev/null; then
	RUNS=${PYRUNS:-7}
	p=$(RUNS=$RUNS time_ms /usr/bin/python3 tests/bench/lathe_matplotlib.py "$case" "$tmp/py")
	echo "python3/matplotlib equivalent: median $p ms"
	echo "$c $p" | awk '{printf "speed-up: %.1fx\n", $2 / $1}'
else
	echo "python3-matplotlib, python3-scipy, python3-yaml not installed: no comparison"
fi
# The solve against a bare dsygvd, on OpenBLAS (when installed) and on the
# reference BLAS: BENCH_SOLVE="500 1000 2000" tests/bench/run.sh
if [ -n "${BENCH_SOLVE:-}" ]; then
	"$build/tests/bench-solve" $BENCH_SOLVE
	LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/lapack:/usr/lib/x86_64-linux-gnu/blas RUNS=1 \
		"$build/tests/bench-solve" $BENCH_SOLVE
fi
# a batch of 100 cases, two at a time
mkdir -p "$tmp/batch"
for i in $(seq 100); do cp cases/lathe.yaml "$tmp/batch/c$i.yaml"; done
s=$(date +%s%N)
"$build/vibreport" -q -j 2 -f json,csv -o "$tmp/batch-out" "$tmp"/batch/*.yaml
e=$(date +%s%N)
echo "batch of 100 cases (-j 2, json+csv): $(( (e - s) / 1000000 )) ms"
