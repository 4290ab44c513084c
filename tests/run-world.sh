#!/bin/bash
# The world around the case file: links in the output folder,
# a commit that cannot finish, signals, ulimit -f, dead runs' temporaries,
# batches (one folder per stem, output through a pipe, a killed batch),
# two runs on one folder, files an earlier run left, SOURCE_DATE_EPOCH.
# Each check failed on the code before it.
# usage: run-world.sh VIBREPORT SOURCE_ROOT [sanitized]   (ASan reserves
# terabytes of address space: the ulimit -v check runs on plain builds)
set -u
prog=$1
root=$2
sanitized=${3:-}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
case=$root/cases/lathe.yaml
leftovers() { find "$1" -name '.*.tmp-*' 2>/dev/null | head -3; }
# from /proc, as a minimal Debian has no procps: the children of a pid, and
# the processes whose command line holds a string (the globs are expanded
# before awk or grep starts, so neither finds itself)
kids_of() { awk -v p="$1" '$4 == p {print $1}' /proc/[0-9]*/stat 2>/dev/null; }
running() { for c in /proc/[0-9]*/cmdline; do tr '\0' ' ' <"$c" 2>/dev/null | grep -qF -- "$1" && echo "${c%/cmdline}"; done; }

# a case that streams for a few seconds: a 300-mass chain, a long transient
long=$tmp/long.yaml
{
	echo "title: long"
	echo "masses:"
	for i in $(seq 300); do echo "  - {name: m$i, mass: 1}"; done
	echo "springs:"
	echo "  - {between: [m1, ground], stiffness: 1.0e4}"
	for i in $(seq 2 300); do echo "  - {between: [m$((i - 1)), m$i], stiffness: 1.0e4}"; done
	echo "excitation: {omega: 3, forces: [{at: m300, amplitude: 1}]}"
	echo "analysis: {csv: all, transient: {duration: 200, samples: 400000}}"
} >"$long"

# a subfolder planted as a link: refused, nothing written through it
mkdir -p "$tmp/elsewhere" "$tmp/o1"
ln -s "$tmp/elsewhere" "$tmp/o1/figures"
"$prog" -q -o "$tmp/o1" "$case" 2>"$tmp/err"
code=$?
[ $code = 73 ] && grep -q "never writes through links" "$tmp/err" && [ -z "$(ls -A "$tmp/elsewhere")" ] &&
	[ -z "$(leftovers "$tmp/o1")" ] && ok || bad "figures/ a link: exit $code, $(cat "$tmp/err"), $(ls -A "$tmp/elsewhere")"

# a final name that is a link is replaced, its target untouched
mkdir -p "$tmp/o2" && echo precious >"$tmp/target"
ln -s "$tmp/target" "$tmp/o2/results.json"
"$prog" -q -f json -o "$tmp/o2" "$case" && [ ! -L "$tmp/o2/results.json" ] && [ "$(cat "$tmp/target")" = precious ] &&
	ok || bad "results.json a link: the link's target was written"

# a commit that cannot finish replaces nothing
mkdir -p "$tmp/o3" && "$prog" -q -f json,csv -o "$tmp/o3" "$case" && cp "$tmp/o3/time-response.csv" "$tmp/before.csv"
rm "$tmp/o3/results.json" && mkdir "$tmp/o3/results.json"
# a --set path is one word: what follows a space was ignored
"$prog" --check --set 'forces[ 0].amplitude junk=5' "$case" >/dev/null 2>"$tmp/err"
code=$?
[ $code = 64 ] && grep -q "^<command line>:1:8: error: --set 'forces\[ 0\].amplitude junk': the path holds a space" "$tmp/err" &&
	ok || bad "--set with a space in its path: exit $code: $(cat "$tmp/err")"
"$prog" -q -f json,csv --set springs.k1.stiffness=4e5 -o "$tmp/o3" "$case" 2>"$tmp/err"
code=$?
[ $code = 73 ] && grep -q "is a folder" "$tmp/err" && cmp -s "$tmp/before.csv" "$tmp/o3/time-response.csv" &&
	[ -z "$(leftovers "$tmp/o3")" ] && ok || bad "commit onto a folder: exit $code, $(cat "$tmp/err"), csv replaced?"

# SIGTERM mid-run: no temporaries left, no folder created, killed by the signal
"$prog" -q -o "$tmp/o4" "$long" 2>/dev/null &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
code=$?
[ $code = 143 ] && [ ! -e "$tmp/o4" ] && ok || bad "SIGTERM: exit $code, left $(ls -A "$tmp/o4" 2>/dev/null)"

# past ulimit -f: exit 74 with a message, nothing left
(
	ulimit -f 200
	exec "$prog" -q -o "$tmp/o5" "$long"
) 2>"$tmp/err"
code=$?
[ $code = 74 ] && grep -q "File too large" "$tmp/err" && [ ! -e "$tmp/o5" ] && ok ||
	bad "ulimit -f: exit $code, $(cat "$tmp/err"), left $(ls -A "$tmp/o5" 2>/dev/null)"

# a dead run's temporaries are removed by the next run into the folder
mkdir -p "$tmp/o6/figures"
: >"$tmp/o6/.results.json.tmp-999999999-abcdef"
: >"$tmp/o6/figures/.modes.svg.tmp-999999999-abcdef"
"$prog" -q -o "$tmp/o6" "$case" && [ -z "$(leftovers "$tmp/o6")" ] && ok || bad "dead run's temporaries left"

# a batch: two cases of one stem are refused; output through a pipe is kept
mkdir -p "$tmp/a" "$tmp/b" && cp "$case" "$tmp/a/case.yaml" && cp "$case" "$tmp/b/case.yaml"
"$prog" -q -j 2 -o "$tmp/o7" "$tmp/a/case.yaml" "$tmp/b/case.yaml" 2>"$tmp/err"
code=$?
[ $code = 64 ] && grep -q "would both write" "$tmp/err" && [ ! -e "$tmp/o7" ] && ok || bad "same stem: exit $code, $(cat "$tmp/err")"
lines=$("$prog" -j 2 --check "$case" "$root/cases/quarter-car.yaml" 2>/dev/null | grep -c ": ok")
[ "$lines" = 2 ] && ok || bad "-j 2 into a pipe: $lines of 2 lines"

# SIGTERM to a batch reaches its children: nothing commits afterwards
cp "$long" "$tmp/long2.yaml"
"$prog" -q -j 2 -o "$tmp/o8" "$long" "$tmp/long2.yaml" 2>/dev/null &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
sleep 2
[ -z "$(ls -A "$tmp/o8" 2>/dev/null)" ] && [ -z "$(running "$tmp/long2.yaml")" ] && ok ||
	bad "batch SIGTERM: $(ls -AR "$tmp/o8" 2>/dev/null | head -5)"

# a batch's worker killed mid-case: that case is reported against its own
# path, a new worker takes the cases left, and they are all written
cp "$long" "$tmp/long3.yaml"
"$prog" -q -j 2 -f json,csv -o "$tmp/o10" "$long" "$tmp/long3.yaml" "$case" "$root/cases/quarter-car.yaml" \
	2>"$tmp/err" &
pid=$!
victim= # the worker writing long3's folder, looked for until it is found (a loaded machine is slow to start it)
for t in $(seq 100); do
	for c in $(kids_of $pid); do
		ls -l "/proc/$c/fd" 2>/dev/null | grep -q "$tmp/o10/long3" && victim=$c
	done
	[ -n "$victim" ] && break
	sleep 0.1
done
[ -n "$victim" ] && kill -KILL "$victim"
wait $pid
code=$?
[ -n "$victim" ] && [ $code = 70 ] && grep -q "long3.yaml: error: killed by signal 9" "$tmp/err" &&
	[ -f "$tmp/o10/long/results.json" ] && [ -f "$tmp/o10/lathe/results.json" ] &&
	[ -f "$tmp/o10/quarter-car/results.json" ] && [ ! -e "$tmp/o10/long3/results.json" ] && ok ||
	bad "batch worker killed: victim '$victim', exit $code, $(cat "$tmp/err"), $(ls "$tmp/o10" 2>/dev/null | tr '\n' ' ')"

# two runs on one folder: the second is refused while the first writes
"$prog" -q -o "$tmp/o9" "$long" 2>/dev/null &
pid=$!
sleep 1
"$prog" -q -o "$tmp/o9" "$case" 2>"$tmp/err"
code=$?
kill -TERM $pid 2>/dev/null
wait $pid 2>/dev/null
[ $code = 73 ] && grep -q "another vibreport is writing this folder" "$tmp/err" && ok ||
	bad "second run on a busy folder: exit $code, $(cat "$tmp/err")"

# files an earlier run left under a run's names go; the user's stay
# (a figure of the user's, logo.png or plot.svg, is no figure of the registry)
"$prog" -q -o "$tmp/o10" "$root/cases/lathe.yaml" && echo mine >"$tmp/o10/notes.txt"
echo logo >"$tmp/o10/figures/logo.png" && echo plot >"$tmp/o10/figures/plot.svg"
"$prog" -q -f json,svg -o "$tmp/o10" "$root/cases/frame-free.yaml"
[ ! -e "$tmp/o10/time-response.csv" ] && [ ! -e "$tmp/o10/report.pdf" ] && [ ! -e "$tmp/o10/figures/exploded.svg" ] &&
	[ -e "$tmp/o10/figures/modes.svg" ] && [ -e "$tmp/o10/notes.txt" ] && [ -e "$tmp/o10/figures/logo.png" ] &&
	[ -e "$tmp/o10/figures/plot.svg" ] && ok ||
	bad "stale files: $(ls "$tmp/o10" "$tmp/o10/figures" | tr '\n' ' ')"

# SOURCE_DATE_EPOCH that is not a time, or past year 9999
for sde in abc 1e9 1700000000abc 253402300800; do
	SOURCE_DATE_EPOCH=$sde "$prog" -q -f json -o "$tmp/o11" "$case" 2>"$tmp/err"
	code=$?
	[ $code = 64 ] && grep -q "SOURCE_DATE_EPOCH" "$tmp/err" && ok || bad "SOURCE_DATE_EPOCH=$sde: exit $code"
done

# a FIFO named as a matrix file or a template is refused, not waited on
mkfifo "$tmp/K.mtx" "$tmp/tpl.yaml"
printf 'title: fifo\nmatrices:\n  mass: [1, 1]\n  stiffness: {file: K.mtx}\n' >"$tmp/fifo.yaml"
timeout 10 "$prog" --check "$tmp/fifo.yaml" 2>"$tmp/err"
code=$?
[ $code = 65 ] && grep -q "not a regular file" "$tmp/err" && ok || bad "FIFO matrix file: exit $code"
timeout 10 "$prog" -q -t "$tmp/tpl.yaml" -o "$tmp/o12" "$case" 2>"$tmp/err"
code=$?
[ $code = 66 ] && grep -q "not a regular file" "$tmp/err" && ok || bad "FIFO template: exit $code"

# a template under the case file's limits: an alias bomb is refused
{
	echo "name: bomb"
	echo "a: &a [x, x, x, x, x, x, x, x, x, x]"
	for i in b c d e f g h; do echo "$i: &$i [*${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}, *${prev:-a}]"; prev=$i; done
	echo "sections: [{type: title}]"
} >"$tmp/bomb.yaml"
timeout 10 "$prog" -q -t "$tmp/bomb.yaml" -o "$tmp/o13" "$case" 2>"$tmp/err"
code=$?
[ $code = 65 ] && [ ! -e "$tmp/o13" ] && ok || bad "template alias bomb: exit $code, $(cat "$tmp/err")"

# no font at all: a clear error before anything is drawn; json needs none
printf '<?xml version="1.0"?>\n<fontconfig><dir>/nonexistent</dir><cachedir>%s/fc</cachedir></fontconfig>\n' "$tmp" >"$tmp/fonts.conf"
FONTCONFIG_FILE=$tmp/fonts.conf "$prog" -q -o "$tmp/o14" "$case" 2>"$tmp/err"
code=$?
[ $code = 66 ] && grep -q "no font to draw with" "$tmp/err" && [ ! -e "$tmp/o14" ] && ok || bad "no font: exit $code"
FONTCONFIG_FILE=$tmp/fonts.conf "$prog" -q -f json -o "$tmp/o15" "$case" && ok || bad "no font, json: exit $?"

# the PDF does not depend on the language of the environment
SOURCE_DATE_EPOCH=1700000000 LANG=he_IL.UTF-8 "$prog" -q -f pdf -o "$tmp/he" "$case" &&
	SOURCE_DATE_EPOCH=1700000000 LANG=C "$prog" -q -f pdf -o "$tmp/c" "$case" &&
	cmp -s "$tmp/he/report.pdf" "$tmp/c/report.pdf" && ok || bad "the PDF differs with LANG"

# -o '' is a usage error; a terminal control in a reference reaches stderr escaped
"$prog" -q -o '' "$case" 2>"$tmp/err"
[ $? = 64 ] && grep -q "names no folder" "$tmp/err" && ok || bad "-o '': $(cat "$tmp/err")"
printf 'title: t\nmasses: [{name: a, mass: 5}]\nsprings: [{between: [a, "g\\e[31m"], stiffness: 100}]\n' >"$tmp/esc.yaml"
"$prog" --check "$tmp/esc.yaml" 2>"$tmp/err"
! grep -q "$(printf '\033')" "$tmp/err" && grep -qF 'g\x1b[31m' "$tmp/err" && ok || bad "ESC reached stderr: $(cat -v "$tmp/err")"

# text sized to itself: a 400-character title of 3-byte characters is printed
# whole, and a path that is not UTF-8 still gives valid JSON and a footer
{
	printf 'title: '
	for i in $(seq 400); do printf '€'; done
	printf '\nmasses: [{name: a, mass: 5}]\nsprings: [{between: [a, ground], stiffness: 100}]\n'
	printf 'excitation: {omega: 3, forces: [{at: a, amplitude: 1}]}\n'
} >"$tmp/euro.yaml"
"$prog" -q -f pdf -o "$tmp/o17" "$tmp/euro.yaml" 2>"$tmp/err" &&
	[ "$(pdftotext "$tmp/o17/report.pdf" - | head -20 | tr -cd '€' | wc -c)" -ge 1200 ] && ! grep -q Pango "$tmp/err" &&
	ok || bad "a 400 x € title: $(head -c 200 "$tmp/err")"
odd=$tmp/$(printf 'bad\377name.yaml')
cp "$case" "$odd"
"$prog" -q -f json,pdf -o "$tmp/o18" "$odd" 2>"$tmp/err" &&
	python3 -c 'import json,sys; json.load(open(sys.argv[1], encoding="utf-8"))' "$tmp/o18/results.json" &&
	pdftotext "$tmp/o18/report.pdf" - | grep -q "SHA-256" && ! grep -q Pango "$tmp/err" && ok ||
	bad "a path that is not UTF-8: $(head -c 200 "$tmp/err")"

# bookmarks are the headings' words: placeholders filled in every heading
# (the measures' and validation's too), markup read, not shown
sed 's/text: Precautionary measures/text: Measures for ${title} \& co/; s/text: Validation against the source/text: Checks of ${title}/' \
	"$root/templates/report.yaml" >"$tmp/bm.yaml"
"$prog" -q -f pdf -t "$tmp/bm.yaml" -o "$tmp/o24" "$case" 2>"$tmp/err" &&
	grep -aqF "/Title (6  Measures for Lathe machine tool, assembled from the stated springs & co)" "$tmp/o24/report.pdf" &&
	grep -aqF "/Title (8  Checks of Lathe machine tool" "$tmp/o24/report.pdf" &&
	! grep -a "/Title" "$tmp/o24/report.pdf" | grep -q '\${\|&amp;' && ok ||
	bad "bookmarks: $(grep -a /Title "$tmp/o24/report.pdf" | tr '\n' ' ')"

# --init writes a starting case that runs as written (no warning), and
# never replaces a file: a second --init is refused, the first file kept
"$prog" -q --init "$tmp/start.yaml" && "$prog" --check "$tmp/start.yaml" >/dev/null 2>"$tmp/err" && [ ! -s "$tmp/err" ] &&
	grep -q "^# start: a starting case" "$tmp/start.yaml" && ok || bad "--init: $(cat "$tmp/err")"
# its modeline names the schema --schema prints, by an absolute path
schema=$(head -n 1 "$tmp/start.yaml" | sed -n 's/^# yaml-language-server: \$schema=\(\/.*\)/\1/p')
"$prog" --schema >"$tmp/schema.json" && [ -n "$schema" ] && cmp -s "$schema" "$tmp/schema.json" && ok ||
	bad "--init's modeline '$(head -n 1 "$tmp/start.yaml")' does not reach the schema"
echo "# mine" >"$tmp/mine.yaml"
"$prog" -q --init "$tmp/mine.yaml" 2>"$tmp/err"
code=$?
[ $code = 73 ] && [ "$(cat "$tmp/mine.yaml")" = "# mine" ] && ! ls -a "$tmp" | grep -q "init-" && ok ||
	bad "--init over a file: exit $code, $(cat "$tmp/err")"

# a CSV that would fill the disk is refused before a byte is written
sed 's/samples: 400000/samples: 1000000/' "$long" >"$tmp/huge.yaml"
start=$(date +%s)
"$prog" -q -f csv -o "$tmp/o19" "$tmp/huge.yaml" 2>"$tmp/err"
code=$?
[ $code = 65 ] && grep -q "transient.csv would take about 7.5 GB" "$tmp/err" && [ ! -e "$tmp/o19" ] &&
	[ $(($(date +%s) - start)) -lt 20 ] && ok || bad "a 7.5 GB CSV: exit $code, $(cat "$tmp/err")"
"$prog" --check "$tmp/huge.yaml" 2>"$tmp/err"
code=$?
[ $code = 65 ] && grep -q "huge.yaml:[0-9]*:[0-9]*: error: transient.csv would take about 7.5 GB" "$tmp/err" && ok ||
	bad "--check of a 7.5 GB CSV: exit $code, $(cat "$tmp/err")"

# a failing run removes every folder it created, however deep
deep=$tmp/d$(printf '/%s' $(seq 40))
"$prog" -q -f csv -o "$deep" "$tmp/huge.yaml" 2>/dev/null
[ ! -e "$tmp/d" ] && ok || bad "40 created folders: $(find "$tmp/d" -maxdepth 3 | head -3)"

# CSVs: the grid as asked (the run-up ends at 3000 rpm, not 3000.0000000000005),
# no -0 (a from_rpm of 0 is said to start at 1 %)
printf 'title: t\nmasses: [{name: a, mass: 5}]\nsprings: [{between: [a, ground], stiffness: 1.0e5}]\nexcitation: {speed_rpm: 600, forces: [{at: a, amplitude: 1}]}\nanalysis: {speed_sweep: {from_rpm: 0, to_rpm: 3000, points: 301}}\n' >"$tmp/grid.yaml"
"$prog" -q -f csv -o "$tmp/o20" "$tmp/grid.yaml" 2>"$tmp/err" &&
	tail -1 "$tmp/o20/speed-sweep.csv" | grep -q '^3000,' && ! grep -q '\(^\|,\)-0\(,\|$\)' "$tmp/o20"/*.csv &&
	grep -q "from_rpm 0: the run-up starts at 1 %" "$tmp/err" && ok || bad "CSV grid: $(tail -1 "$tmp/o20/speed-sweep.csv" | cut -c1-40) $(cat "$tmp/err")"

# under ulimit -v below what the libraries reserve: a prompt error, nothing
# left; at 200000, below OpenBLAS's own 128 MiB buffer, its threads retry the
# allocation forever, so the limit must be told before the pool is joined,
# and whatever is asked (--version, a bad option) must end
limited() { # KIB ARGS...: run vibreport under ulimit -v KIB, 60 s at most
	kib=$1
	shift
	(
		ulimit -v "$kib"
		exec timeout 60 "$prog" "$@"
	) >"$tmp/out" 2>"$tmp/err"
}
if [ "$sanitized" != sanitized ]; then
	for kib in 300000 200000; do
		start=$(date +%s)
		limited $kib -q -o "$tmp/o16" "$case"
		code=$?
		[ $code = 70 ] && grep -q "address space is limited" "$tmp/err" && [ ! -e "$tmp/o16" ] &&
			[ $(($(date +%s) - start)) -lt 5 ] && ok || bad "ulimit -v $kib: exit $code, $(cat "$tmp/err")"
	done
	limited 200000 --version
	code=$?
	[ $code = 0 ] && grep -q "^vibreport " "$tmp/out" && ok || bad "ulimit -v 200000 --version: exit $code"
	limited 200000 --no-such-option
	code=$?
	[ $code = 64 ] && ok || bad "ulimit -v 200000 --no-such-option: exit $code"
fi

# glibc's printf and OpenBLAS: the program's own code (its libraries and
# main) defines and calls none of their internals; with -Dprintf_fast=true,
# src/cli/printfext.c takes glibc's __snprintf_chk and register_printf_*
# for the process, as the dynamic linker binds them
build_dir=$(dirname "$prog")
own=$(find "$build_dir/src" -name 'libvr*.a'; find "$build_dir/vibreport.p" -name '*.o')
internal='__snprintf_chk|__vsnprintf_chk|register_printf_[a-z]*|blas_thread_shutdown_|blas_server_avail'
if [ "${4:-libc_printf}" = libc_printf ]; then
	# shellcheck disable=SC2086
	! nm $own 2>/dev/null | grep -Eq " [TUDBR] ($internal)\$" && ok ||
		bad "the program's code names a library's internal: $(nm $own 2>/dev/null | grep -E " ($internal)\$" | head -2)"
	! nm -D "$prog" | grep -Eq " T ($internal)\$" && ok || bad "the program exports a libc symbol: $(nm -D "$prog" | grep -E " T ($internal)\$")"
else
	LD_DEBUG=bindings "$prog" --version >/dev/null 2>"$tmp/bind"
	# libquadmath's printf handlers are refused: its calls bind to the
	# executable, never to glibc, whose printf then stays on its fast path
	if ldd "$prog" 2>/dev/null | grep -q libquadmath; then
		grep -q "libquadmath.* to [^ ]*vibreport .*register_printf_type" "$tmp/bind" &&
			! grep -q "libquadmath.* to [^ ]*libc\.so.*register_printf" "$tmp/bind" && ok ||
			bad "libquadmath's printf handlers reach glibc: $(grep register_printf "$tmp/bind" | head -2)"
	elif nm "$prog" 2>/dev/null | grep -q ' quadmath_snprintf$'; then
		nm -D "$prog" | grep -q ' T register_printf_type$' && ! nm -D "$prog" | grep -q ' U register_printf' && ok ||
			bad "the program imports glibc's register_printf_*: $(nm -D "$prog" | grep register_printf | head -2)"
	fi
	# Cairo's "%f" goes to the program's __snprintf_chk
	grep -q "libcairo\.so.* to [^ ]*vibreport .*__snprintf_chk" "$tmp/bind" && ok ||
		bad "Cairo's snprintf reaches glibc directly: $(grep 'libcairo.*__snprintf_chk' "$tmp/bind" | head -1)"
fi

# a case path's terminal controls (ESC, C1's CSI U+009B) are escaped on
# stdout's summary lines as in diagnostics, never printed raw
odd=$(printf '%s/esc\033[31m\302\233x.yaml' "$tmp")
cp "$root/tests/data/one-mass-reference.yaml" "$odd"
"$prog" -f json -o "$tmp/esc" "$odd" >"$tmp/esc-out" 2>&1
grep -qF 'esc\x1b[31m\x9bx.yaml: wrote' "$tmp/esc-out" && ! grep -q "$(printf '\033')" "$tmp/esc-out" &&
	! grep -q "$(printf '\302\233')" "$tmp/esc-out" && ok || bad "controls printed raw: $(od -c "$tmp/esc-out" | head -2)"

# a case file whose stem names no folder of its own (".yaml", "...yaml"):
# refused, and nothing written into the output's parent or over a user's file
mkdir -p "$tmp/stem/OUT" && echo mine >"$tmp/stem/results.json" && cp "$root/tests/data/one-mass-reference.yaml" "$tmp/stem/one.yaml"
for name in .yaml ...yaml; do
	cp "$root/tests/data/one-mass-reference.yaml" "$tmp/stem/$name"
	(cd "$tmp/stem" && "$prog" -q -o OUT "$name" one.yaml 2>"$tmp/stem-err" >/dev/null)
	code=$?
	[ $code = 64 ] && [ "$(cat "$tmp/stem/results.json")" = mine ] && grep -q "no folder of its own" "$tmp/stem-err" &&
		ok || bad "case file '$name': exit $code, $(cat "$tmp/stem-err")"
	rm -f "$tmp/stem/$name"
done
# a SIGTERM that lands between the commit's renames (the shim raises it
# after the first): the run dies of it, but only once every file is in
# place, so the folder holds this run whole and none of the last one's
if [ "$sanitized" != sanitized ] && [ -n "${5:-}" ]; then
	sed 's/stiffness: 800/stiffness: 900/' "$root/tests/data/one-mass-reference.yaml" >"$tmp/stiffer.yaml"
	cp "$root/tests/data/one-mass-reference.yaml" "$tmp/stiffer-old.yaml"
	"$prog" -q -f json,csv -o "$tmp/torn" "$tmp/stiffer-old.yaml" >/dev/null 2>&1
	cp -r "$tmp/torn" "$tmp/torn-old"
	LD_PRELOAD=$5 "$prog" -q -f json,csv -o "$tmp/torn" "$tmp/stiffer.yaml" >/dev/null 2>&1
	code=$?
	same=0
	for f in "$tmp/torn-old"/*; do
		cmp -s "$f" "$tmp/torn/$(basename "$f")" && same=$((same + 1))
	done
	[ $code = 143 ] && [ $same = 0 ] && [ -z "$(find "$tmp/torn" -name '.*tmp-*')" ] && ok ||
		bad "SIGTERM between the renames: exit $code, $same files of the last run left: $(ls -a "$tmp/torn")"
fi
echo "world: $pass passed, $fail failed"
[ "$fail" = 0 ]
