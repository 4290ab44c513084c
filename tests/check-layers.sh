#!/bin/sh
# The layers of src/, lowest first: a module may include the headers of its
# own layer and of the layers below, never above (the pipeline calls down).
# The build enforces the libraries (the solver has no Cairo include path);
# this enforces the project's own headers, which share one folder.
# usage: check-layers.sh SRCDIR
set -u
src=$1
layer_of() {
	case $1 in
	diag | format | format_pow5 | cplx | units | jsonw) echo 0 ;;
	case | casewalk | casebody | caseunits | caseexcite | caseanalysis | caseset | mtx | schema | prescan | quantity | starter | caseschema) echo 1 ;;
	model | modal | response | sweep | critical | transient | measures | reference | elements | cmodes | refnote | results) echo 2 ;;
	output | export | csv | junit | batch) echo 3 ;;
	analyse | stage) echo 4 ;;
	plot | figures | modefig | schematic | schemnet | sweepfig | speedmap | studyfig | template | doc | tables | text | pages | report) echo 5 ;;
	main | mancase | printfext) echo 6 ;;
	*) echo "" ;;
	esac
}
bad=0
for f in "$src"/*.c "$src"/*.h; do
	mod=$(basename "$f"); mod=${mod%.*}
	own=$(layer_of "$mod")
	if [ -z "$own" ]; then
		echo "$f: module '$mod' has no layer in check-layers.sh"; bad=1; continue
	fi
	for inc in $(sed -n 's/^#include "\([a-z_]*\)\.h".*/\1/p' "$f"); do
		[ "$inc" = config ] && continue
		l=$(layer_of "$inc")
		if [ -z "$l" ]; then
			echo "$f: includes unknown header $inc.h"; bad=1
		elif [ "$l" -gt "$own" ]; then
			echo "$f: layer $own includes $inc.h of layer $l (modules call down, never up)"; bad=1
		fi
	done
	if [ "$own" -lt 5 ] && grep -qE '^#include <(cairo|pango|glib)' "$f"; then
		echo "$f: layer $own includes Cairo/Pango/GLib (only the render layer draws)"; bad=1
	fi
done
# sizes a reader can hold (CODING_STYLE.md): files up to 1000 lines, and
# functions (their braces alone on a line, as the style writes them) up to 120
for f in "$src"/*.c; do
	n=$(wc -l <"$f")
	[ "$n" -le 1000 ] || { echo "$f: $n lines (at most 1000: split it by job)"; bad=1; }
	awk -v f="$f" '/^\{$/ { start = NR } /^\}$/ && start { if (NR - start > 120) printf "%s:%d: a function of %d lines (at most 120)\n", f, start, NR - start; start = 0 }' "$f" | grep . && bad=1
done
[ $bad = 0 ] && echo "layers: ok"
exit $bad
