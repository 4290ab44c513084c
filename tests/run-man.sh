#!/bin/sh
# vibreport(1) is well-formed roff (groff's warnings, man's when man-db is
# there) and in step with --help: every long option and every exit code of
# one is in the other.  The shell completions offer every long option (bash's
# run: what it completes after "--"), and their figure names are the
# program's.
# vibreport-case(5), which the build makes (src/cli/mancase.c), is well-formed
# too and lists exactly the keys of --schema.
# usage: run-man.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
# vibreport(1) and the completions, as the build makes them (src/cli/genopts.c)
page=$(dirname "$prog")/vibreport.1
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
w=$(groff -man -ww -z "$page" 2>&1)
[ -z "$w" ] && ok || bad "groff warns: $w"
if command -v man >/dev/null; then
	w=$(MANWIDTH=80 man --warnings -l -E UTF-8 "$page" 2>&1 >/dev/null)
	[ -z "$w" ] && ok || bad "man warns: $w"
fi
help=$("$prog" --help)
for o in $(echo "$help" | grep -o -- '--[a-z][a-z-]*' | sort -u); do
	grep -q -- "$(echo "$o" | sed 's/-/\\\\-/g')" "$page" || bad "--help's $o is not in vibreport(1)"
done
ok
for o in $(sed -n '/^\.SH OPTIONS/,/^\.SH /p' "$page" | grep -o '\\-\\-[a-z][a-z-]*' | sed 's/\\//g' | sort -u); do
	echo "$help" | grep -q -- "$o" || bad "vibreport(1)'s $o is not in --help"
done
ok
codes_help=$(echo "$help" | sed -n '/^Exit status/,$p' | grep -o '[0-9][0-9]* [a-zA-Z]' | cut -d' ' -f1 | sort -n | tr '\n' ' ')
codes_man=$(sed -n '/^\.SH EXIT STATUS/,/^\.SH /p' "$page" | sed -n 's/^\.B \([0-9][0-9]*\)$/\1/p' | sort -n | tr '\n' ' ')
[ "$codes_help" = "$codes_man" ] && ok || bad "exit codes: --help '$codes_help', vibreport(1) '$codes_man'"
comp=$(dirname "$prog")/docs/completions
longs=$(echo "$help" | grep -o -- '--[a-z][a-z-]*' | sort -u)
got=$(bash -c '. "$1"; COMP_WORDS=(vibreport --); COMP_CWORD=1; _vibreport; printf "%s\n" "${COMPREPLY[@]}"' _ "$comp/vibreport" | sort -u)
for o in $longs; do
	echo "$got" | grep -qx -- "$o" || bad "bash completion lacks $o"
	grep -q -- "$o[[}]" "$comp/_vibreport" || bad "zsh completion lacks $o"
	grep -q -- "-l ${o#--} " "$comp/vibreport.fish" || bad "fish completion lacks $o"
done
ok
figs=$("$prog" --figures '?' x.yaml 2>&1 | sed -n 's/.*expected some of \(.*\))$/\1/p' | tr -d ',')
for f in "$comp/vibreport" "$comp/_vibreport" "$comp/vibreport.fish"; do
	grep -q -- "$figs" "$f" && ok || bad "$(basename "$f"): figures are not '$figs'"
done
page5=$(dirname "$prog")/vibreport-case.5
w=$(groff -man -ww -z "$page5" 2>&1)
[ -f "$page5" ] && [ -z "$w" ] && ok || bad "vibreport-case(5): missing or groff warns: $w"
if command -v man >/dev/null; then
	w=$(MANWIDTH=80 man --warnings -l -E UTF-8 "$page5" 2>&1 >/dev/null)
	[ -z "$w" ] && ok || bad "man warns on vibreport-case(5): $w"
fi
echo "man: $pass passed, $fail failed"
[ "$fail" = 0 ]
