#!/bin/sh
# Benchmark (not a test): medians over repeated runs of
#   1. the paper case's full default run (PDF, SVG, JSON, CSV), against the
#      floor (tests/bench/floor.c: Pango and Cairo drawing as many texts and
#      vertices as the run draws, counted by tests/bench/drawcount.c: the
#      run's own texts, and synthetic ones) and the equivalent
#      Python/matplotlib script when python3-matplotlib is there; its CPU
#      time against its wall time, and on one core;
#   2. chains and FE-like models of n = 500, 2000, 5000 DOF: the solve against
#      a bare LAPACKE_dsygvd on the same matrices and BLAS (bench-solve), and
#      the full default run with its stage times and peak memory (--timings);
#   3. a 10^6-sample time history of 50 masses; a 10^4-point frequency
#      response and run-up; a batch of 100 cases.
# usage: tests/bench/run.sh [BUILD_DIR]        (run from the project root)
#   SIZES="500 2000"  the model sizes (default 500 2000 5000)
#   RUNS=N            repetitions of the short runs (default 11; large ones 3)
#   REFERENCE=1       also the solve on the reference BLAS/LAPACK
set -eu
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prog=$build/vibreport
median() { sort -n | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
time_ms() { # runs command... -> median wall milliseconds
	n=$1
	shift
	for i in $(seq "$n"); do
		s=$(date +%s%N); "$@" >/dev/null 2>&1; e=$(date +%s%N)
		echo $(( (e - s) / 1000 ))
	done | median | awk '{printf "%.1f", $1 / 1000}'
}
cpu_wall() { # runs command... -> mean CPU (user + system) and wall milliseconds a run
	n=$1
	shift
	s=$(date +%s%N)
	cpu=$( (for i in $(seq "$n"); do "$@" >/dev/null 2>&1; done; times) | tail -1 |
		awk '{t = 0; for (i = 1; i <= 2; i++) {split($i, p, /[ms]/); t += p[1] * 60 + p[2]}; print t}')
	e=$(date +%s%N)
	echo "$cpu $s $e $n" | awk '{printf "%.1f %.1f", $1 * 1000 / $4, ($3 - $2) / 1e6 / $4}'
}
echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GB", $2 / 1048576}' /proc/meminfo), $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
"$prog" --version | head -2

echo "== 1. the paper case"
case=cases/lathe-paper.yaml
"$prog" -q -o "$tmp/warm" "$case" # warm the font cache
c=$(time_ms "${RUNS:-11}" "$prog" -q -o "$tmp/c" "$case")
echo "vibreport full default run ($case): median $c ms"
# the floor: Pango and Cairo alone drawing as much as the run draws
# (counted by the drawcount shim), with a layout per distinct text: the
# run's own layouts (drawcount writes them), and synthetic texts
shim=$(realpath "$build/tests/libdrawcount.so")
set -- $(DRAWCOUNT_TEXTS="$tmp/texts" LD_PRELOAD=$shim "$prog" -q -o "$tmp/count" "$case" 2>&1 | sed -n 's/^drawcount: //p')
echo "drawn: PDF $1 texts ($2 distinct, $3 bytes on average), $4 vertices, $5 pages; SVG $6 texts ($7 distinct), $9 vertices, ${10} files"
"$build/tests/floor" "$tmp/floor-warm" "$@" "$tmp/texts"
fc=$(time_ms "${RUNS:-11}" "$build/tests/floor" "$tmp/floor" "$@" "$tmp/texts")
fl=$(time_ms "${RUNS:-11}" "$build/tests/floor" "$tmp/floor" "$@")
echo "floor (tests/bench/floor.c), the run's own texts (their fonts, markup, wrapped paragraphs): median $fc ms"
echo "floor, synthetic texts (as many, one font, one line of the mean length each): median $fl ms"
echo "$c $fc $fl" | awk '{printf "vibreport / floor: %.2fx (target <= 1.3x); against the synthetic floor %.2fx\n", $1 / $2, $1 / $3}'
# CPU against wall time, and the same run on one core: the same work, so
# what two cores add beyond it is all there is to spin
cw=$(cpu_wall "${RUNS:-11}" "$prog" -q -o "$tmp/c" "$case")
c1=$(cpu_wall "${RUNS:-11}" taskset -c 0 "$prog" -q -o "$tmp/c" "$case")
fw=$(cpu_wall "${RUNS:-11}" "$build/tests/floor" "$tmp/floor" "$@" "$tmp/texts")
echo "$cw $c1 $fw" | awk '{printf "CPU: vibreport %.1f ms on %.1f ms wall, %.2fx (target <= 1.15x); on one core %.1f ms; the floor %.2fx\n", $1, $2, $1 / $2, $3, $5 / $6}'
if /usr/bin/python3 -c 'import matplotlib, scipy, yaml' 2>/dev/null; then
	p=$(time_ms 5 /usr/bin/python3 tests/bench/lathe_matplotlib.py "$case" "$tmp/py")
	echo "python3/matplotlib equivalent: median $p ms"
	echo "$c $p" | awk '{printf "speed-up: %.1fx (target >= 12x)\n", $2 / $1}'
fi

echo "== 2. large models"
cases=
for n in ${SIZES:-500 2000 5000}; do
	for kind in chain fe; do
		cases="$cases $(sh tests/bench/gen-case.sh "$kind" "$n" "$tmp/models")"
	done
done
RUNS=${SOLVE_RUNS:-3} "$build/tests/bench-solve" $cases
if [ -n "${REFERENCE:-}" ]; then
	echo "-- the reference BLAS/LAPACK"
	LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/lapack:/usr/lib/x86_64-linux-gnu/blas RUNS=1 \
		"$build/tests/bench-solve" $cases
fi
echo "-- full default runs (median of ${BIG_RUNS:-3}; the line is the median run's)"
for f in $cases; do
	for i in $(seq "${BIG_RUNS:-3}"); do
		"$prog" -q --timings -o "$tmp/big" "$f" 2>&1 >/dev/null | grep 'timings:' || true
		rm -rf "$tmp/big"
	done | awk -F'total ' '{split($2, t, " "); print t[1], $0}' | sort -n | awk '{v[NR] = $0} END {print v[int((NR+1)/2)]}' |
		cut -d' ' -f2- | sed "s|$tmp/models/||"
done

echo "-- the lowest 50 modes only (analysis.modes: 50), one run each"
for f in $cases; do
	case $f in *fe-*) ;; *) continue ;; esac
	printf 'analysis:\n  modes: 50\n' >>"$f"
	"$prog" -q --timings -o "$tmp/big" "$f" 2>&1 >/dev/null | grep 'timings:' | sed "s|$tmp/models/||; s|timings|modes 50: timings|"
	rm -rf "$tmp/big"
done

echo "== 3. long runs and batches"
long=$(sh tests/bench/gen-case.sh chain 50 "$tmp/long")
sed 's/^damping:/analysis:\n  time: {end: 10, samples: 1000000}\ndamping:/' "$long" >"$tmp/long/chain-50-long.yaml"
s=$(date +%s%N)
"$prog" -q --timings -f csv,svg -o "$tmp/long-out" "$tmp/long/chain-50-long.yaml" 2>&1 | sed "s|$tmp/long/||"
e=$(date +%s%N)
echo "50 masses, 10^6 time samples, -f csv,svg: $(( (e - s) / 1000000 )) ms, time-response.csv $(du -m "$tmp/long-out/time-response.csv" | cut -f1) MB"
# the paper case's 6 DOFs at 10^6 samples (6 x 10^6 values): what the long
# trace adds to -f pdf and -f pdf,svg, and the files' sizes
sed 's/samples: 2000}/samples: 1000000}/' "$case" >"$tmp/long-paper.yaml"
for f in pdf pdf,svg; do
	a=$(time_ms 3 "$prog" -q -f "$f" -o "$tmp/lp-short" "$case")
	b=$(time_ms 3 "$prog" -q -f "$f" -o "$tmp/lp-long" "$tmp/long-paper.yaml")
	echo "$a $b $f" | awk '{printf "paper case at 10^6 samples, -f %s: %.0f ms against %.0f ms, adds %.2f s (target <= %s s)\n", $3, $2, $1, ($2 - $1) / 1000, $3 == "pdf" ? "0.3" : "0.6"}'
done
svgmax=$(ls -S "$tmp/lp-long/figures" | head -1)
echo "paper case at 10^6 samples: report.pdf $(( $(stat -c %s "$tmp/lp-long/report.pdf") / 1024 )) KB (target <= 100), largest SVG $svgmax $(( $(stat -c %s "$tmp/lp-long/figures/$svgmax") / 1024 )) KB (target <= 200)"
sed 's/^analysis:/analysis:\n  frequency_response: {points: 10000}\n  speed_sweep: {points: 10000}/' cases/lathe.yaml >"$tmp/sweep.yaml"
w=$(time_ms "${RUNS:-11}" "$prog" -q -f json,csv -o "$tmp/sweep-out" "$tmp/sweep.yaml")
echo "lathe, 10^4-point frequency response + 10^4-point run-up, -f json,csv: median $w ms"
mkdir -p "$tmp/batch"
for i in $(seq 100); do cp cases/lathe.yaml "$tmp/batch/c$i.yaml"; done
b=$(time_ms 3 "$prog" -q -j "$(nproc)" -f json,csv -o "$tmp/batch-out" "$tmp"/batch/*.yaml)
echo "batch of 100 cases (-j $(nproc), json+csv): median $b ms"
