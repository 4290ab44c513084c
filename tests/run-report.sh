#!/bin/sh
# The report: every template renders every shipped case; page counts, text,
# metadata, SVG validity, PNG output, determinism, and template errors.
# usage: run-report.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if "$@"; then ok; else bad "$*"; fi; }
unset SOURCE_DATE_EPOCH

for t in "$root"/templates/*.yaml; do
	tn=$(basename "$t" .yaml)
	for c in "$root"/cases/*.yaml; do
		cn=$(basename "$c" .yaml)
		out="$tmp/$tn-$cn"
		if ! "$prog" -q -t "$t" -o "$out" "$c"; then bad "$tn/$cn: exit $?"; continue; fi
		ok
		pages=$(pdfinfo "$out/report.pdf" | sed -n 's/^Pages: *//p')
		[ "${pages:-0}" -ge 2 ] && [ "${pages:-0}" -le 12 ] && ok || bad "$tn/$cn: $pages pages"
		pdftotext -layout "$out/report.pdf" "$out/report.txt" && ok || bad "$tn/$cn: pdftotext"
		forced="lies steady"
		grep -q '"analysis": "modal"' "$out/results.json" && forced="modal"
		! grep -q "$(printf '\357\277\275')" "$out/report.txt" && ok || bad "$tn/$cn: a U+FFFD in the text"
		for want in "Natural frequencies" "vibreport" "page 1 of $pages" $forced; do
			grep -qi "$want" "$out/report.txt" && ok || bad "$tn/$cn: no '$want' in the text"
		done
		# headings count 1, 2, 3... in page order (the contents, then the
		# text): a heading over nothing is dropped, not misplaced
		grep -A2 -E 'type: (heading|measures|validation)' "$t" | sed -n 's/^ *text: //p' >"$out/headings"
		awk -v list="$out/headings" '
			BEGIN { while ((getline h < list) > 0) want[h] = 1 }
			{ l = $0; gsub(/\f/, "", l) } # a page starts with a form feed
			match(l, /^ *[0-9]+ +/) {
				k = l; sub(/^ */, "", k); sub(/ .*/, "", k); h = substr(l, RLENGTH + 1); sub(/ +$/, "", h)
				if (h in want) { if (k == 1) n = 0; n++; if (k != n) bad = 1 }
			}
			END { exit bad || !n }' "$out/report.txt" && ok || bad "$tn/$cn: section numbers out of order"
		grep -q "^study:" "$c" || ! grep -q "Parameter study" "$out/report.txt" && ok ||
			bad "$tn/$cn: a Parameter study heading without a study"
		title=$(sed -n 's/^title: //p' "$c")
		pdfinfo "$out/report.pdf" | grep -q "^Title: *$title" && ok || bad "$tn/$cn: PDF title"
		for s in "$out"/figures/*.svg; do
			rsvg-convert -f png -o "$out/check.png" "$s" 2>"$out/rsvg.err" && [ -s "$out/check.png" ] && ok ||
				bad "$tn/$cn: $(basename "$s") does not render: $(cat "$out/rsvg.err")"
		done
		# the lathes: the paper's four figures; the engineering report adds
		# frequency response, run-up, the critical-speed map and start-up
		# (every case: at least the model and its modes)
		n=$(ls "$out"/figures/*.svg | wc -l)
		want=4
		[ "$tn" = report ] && want=8
		case $cn in lathe*) ;; *) [ "$n" -ge 2 ] && want=$n ;; esac
		[ "$n" = $want ] && ok || bad "$tn/$cn: $n SVG figures (expected $want)"
	done
done

# numbers in the report agree with the paper (independent of our own output)
txt="$tmp/report-lathe-paper/report.txt"
for want in 41.8694 63.2456 149.154 4.4209 "34.77 µm" "1750 rpm"; do
	grep -q "$want" "$txt" && ok || bad "paper report lacks $want"
done
grep -q "29.5966" "$tmp/report-lathe/report.txt" && ok || bad "lathe report lacks 29.5966"
# the modes table's effective mass is results.json's: mode 1's share and
# the degenerate group's sum, on the group's first row
"$prog" -q -f json -o "$tmp/part" "$root/cases/lathe-paper.yaml"
want=$(python3 -c 'import json, sys
p = json.load(open(sys.argv[1]))["participation"]
print("%#.3g %#.4g %#.3g (modes 2–5) %#.4g" % (p["fraction"][0] * 100, p["cumulative"][0] * 100,
      sum(p["fraction"][1:5]) * 100, p["cumulative"][4] * 100))' "$tmp/part/results.json")
set -- $want
grep -Eq "^ *1 +41.8694 .* $1 +$2( |$)" "$txt" && grep -Eq "^ *2 +63.2456 .* $3 \\(modes 2–5\\) +$6 " "$txt" && ok ||
	bad "modes table: effective mass not '$want': $(grep -E '^ *[12] ' "$txt" | head -2)"
for want in "Precautionary measures" "Critical speeds" "Sudden-onset transient" "Damping model" "absorber" \
	"each force held at its amplitude" "Separation (API 684)"; do
	grep -q "$want" "$tmp/report-lathe/report.txt" && ok || bad "the engineering report lacks '$want'"
done

# determinism: same inputs, same bytes; SOURCE_DATE_EPOCH is honoured
"$prog" -q -f pdf,svg,png -o "$tmp/d1" "$root/cases/lathe-paper.yaml"
"$prog" -q -f pdf,svg,png -o "$tmp/d2" "$root/cases/lathe-paper.yaml"
# every file: Cairo names an SVG's page group by its process-wide count of
# surfaces ("surface12"), which the SVGs' surfaces, made in order before any
# thread starts, make the same every run
for f in $(cd "$tmp/d1" && find . -type f | sort); do
	cmp -s "$tmp/d1/$f" "$tmp/d2/$f" && ok || bad "not deterministic: $f"
done
[ "$(cd "$tmp/d1" && find . -type f | wc -l)" -ge 17 ] && ok || bad "fewer than the PDF and 8 figures twice"
# and a figure's file is the same drawn alone as beside the others, but
# for that count (Cairo's bytes are written as Cairo writes them)
"$prog" -q -f svg --figures modes -o "$tmp/d4" "$root/cases/lathe-paper.yaml"
sed 's/id="surface[0-9]*"/id="surface"/' "$tmp/d1/figures/modes.svg" >"$tmp/d1-modes.svg"
sed 's/id="surface[0-9]*"/id="surface"/' "$tmp/d4/figures/modes.svg" >"$tmp/d4-modes.svg"
cmp -s "$tmp/d1-modes.svg" "$tmp/d4-modes.svg" && ok || bad "modes.svg differs drawn alone"
[ "$(grep -c 'id="surface' "$tmp/d4/figures/modes.svg")" = 1 ] && ok || bad "modes.svg: not one page group"
SOURCE_DATE_EPOCH=1700000000 "$prog" -q -f pdf -o "$tmp/d3" "$root/cases/lathe-paper.yaml"
pdfinfo "$tmp/d3/report.pdf" | grep -q "CreationDate:.*2023" && ok || bad "SOURCE_DATE_EPOCH not used"
pdftotext "$tmp/d3/report.pdf" - | grep -q "2023-11-14" && ok || bad "provenance date missing"

# PNG figures at a chosen resolution
"$prog" -q -f png --dpi 100 -o "$tmp/png" "$root/cases/lathe.yaml"
for f in schematic modes responses exploded; do
	head -c 8 "$tmp/png/figures/$f.png" | od -An -tx1 | grep -q "89 50 4e 47" && ok || bad "no PNG for $f"
done
[ ! -e "$tmp/png/report.pdf" ] && [ ! -e "$tmp/png/results.json" ] && ok || bad "-f png wrote other formats"

# template errors
"$prog" -q -t nosuch -o "$tmp/x" "$root/cases/lathe.yaml" 2>"$tmp/err"
[ $? = 66 ] && grep -q "cannot open template" "$tmp/err" && ok || bad "missing template: $(cat "$tmp/err")"
for t in "$root"/tests/bad-templates/*.yaml; do
	"$prog" -q -t "$t" -o "$tmp/x" "$root/cases/lathe.yaml" 2>"$tmp/err"
	code=$?
	[ $code = 65 ] && grep -Eq "^$t:[0-9]+:[0-9]+: error: " "$tmp/err" && ok || bad "$(basename "$t"): exit $code: $(cat "$tmp/err")"
	[ ! -e "$tmp/x/report.pdf" ] && ok || bad "$(basename "$t") left a report"
done
# a caption is the template's text: its placeholders are filled in, its
# ampersand escaped
printf 'sections:\n  - type: title\n  - {type: figure, name: modes, caption: "Modes of ${dof} DOF & more"}\n  - {type: table, name: frequencies, caption: "Frequencies, ${dof} DOF"}\n' >"$tmp/capt.yaml"
"$prog" -q -f pdf -t "$tmp/capt.yaml" -o "$tmp/capt" "$root/cases/lathe-paper.yaml" &&
	pdftotext "$tmp/capt/report.pdf" - | grep -q "Figure 1. Modes of 6 DOF & more" &&
	pdftotext "$tmp/capt/report.pdf" - | grep -q "Table 1. Frequencies, 6 DOF" && ok ||
	bad "captions: $(pdftotext "$tmp/capt/report.pdf" - 2>&1 | grep -E 'Figure 1|Table 1')"
# loads that are all zero: nothing vibrates, and no share of a zero is printed
printf 'title: zero loads\nmasses: [{name: a, mass: 1}, {name: b, mass: 1}, {name: c, mass: 1}]\nsprings: [{between: [a, ground], stiffness: 1000}, {between: [a, b], stiffness: 1000}, {between: [b, c], stiffness: 1000}]\ndamping: {ratio: 0.02}\nexcitation: {omega: 10, forces: [{at: a, amplitude: 0}]}\n' >"$tmp/zero.yaml"
"$prog" -q -f pdf -o "$tmp/zero" "$tmp/zero.yaml" 2>/dev/null && pdftotext "$tmp/zero/report.pdf" "$tmp/zero.txt" &&
	grep -q "Nothing vibrates at the operating point" "$tmp/zero.txt" && ! grep -q "n/a" "$tmp/zero.txt" && ok ||
	bad "all-zero loads: $(grep -n 'n/a\|largest vibration' "$tmp/zero.txt" | head -2)"
# --figures naming a figure the case has nothing for says so
"$prog" -q -f svg --figures study -o "$tmp/nostudy" "$root/cases/lathe-paper.yaml" 2>"$tmp/err"
grep -q "warning: --figures study: the case has nothing for it to draw" "$tmp/err" && ok ||
	bad "--figures study on a case without a study: $(cat "$tmp/err")"
# the paper template names no lathe for another model
"$prog" -q -t paper -f pdf -o "$tmp/paper-shaft" "$root/cases/torsional-shaft.yaml" 2>/dev/null &&
	pdftotext "$tmp/paper-shaft/report.pdf" - | grep -q "Figure 1. Discretised model of the 3 degrees of freedom." &&
	! pdftotext "$tmp/paper-shaft/report.pdf" - | grep -qi "lathe\|against the paper" && ok ||
	bad "the paper template on a shaft: $(pdftotext "$tmp/paper-shaft/report.pdf" - | grep -i 'lathe\|Figure 1' | head -2)"
# fonts.family is a family's name: Pango's style words in it do nothing
# ("Rotated-Left" turned every glyph, and the text read nothing)
printf 'fonts: {family: "DejaVu Sans Rotated-Left"}\nsections:\n  - type: title\n  - {type: table, name: frequencies}\n' >"$tmp/rot.yaml"
"$prog" -q -f pdf -t "$tmp/rot.yaml" -o "$tmp/rot" "$root/cases/lathe-paper.yaml" &&
	pdftotext -layout "$tmp/rot/report.pdf" - | grep -q "Natural frequencies" && ok || bad "fonts.family took style words"
# a paragraph longer than a block holds is said at its line, never cut
{ printf 'sections:\n  - type: title\n  - type: paragraph\n    text: "'; head -c 9000 /dev/zero | tr '\0' 'x'; printf '"\n'; } >"$tmp/long.yaml"
"$prog" -q -t "$tmp/long.yaml" -o "$tmp/long" "$root/cases/lathe.yaml" 2>"$tmp/err"
code=$?
[ $code = 65 ] && grep -q "^$tmp/long.yaml:3:5: error: the text, its placeholders filled in and its markup escaped, is over 8191 bytes" "$tmp/err" &&
	[ ! -e "$tmp/long/report.pdf" ] && ok || bad "a 9000-byte paragraph: exit $code: $(cat "$tmp/err")"
# the footer's checksum is of the bytes parsed, also when they came down a pipe
want=$(sha256sum "$root/cases/lathe.yaml" | cut -c1-12)
"$prog" -q -f pdf -o "$tmp/pipe" /dev/stdin <"$root/cases/lathe.yaml"
pdftotext "$tmp/pipe/report.pdf" - | grep -q "SHA-256 $want" && ok || bad "piped case: footer checksum is not $want"
# a template's misspelt key gets the case files' 'did you mean'
printf 'page: {sise: A4}\nsections:\n  - type: title\n' >"$tmp/typo.yaml"
"$prog" -q -t "$tmp/typo.yaml" -o "$tmp/typo" "$root/cases/lathe.yaml" 2>"$tmp/err"
grep -q "^$tmp/typo.yaml:1:8: error: unknown key 'sise' in page (did you mean 'size'?)$" "$tmp/err" && ok ||
	bad "template typo: $(cat "$tmp/err")"
# a modal analysis (no excitation): the modes and checks, no response
# sections, no time response, results.json says so
printf 'title: frame\nmasses: [{name: m1, mass: 2000}, {name: m2, mass: 1000}]\nsprings: [{between: [m1, ground], stiffness: 4.0e6}, {between: [m1, m2], stiffness: 2.0e6}]\n' >"$tmp/modal.yaml"
for tpl in report paper; do
	"$prog" -q -t $tpl -o "$tmp/modal-$tpl" "$tmp/modal.yaml" 2>"$tmp/err" && ! grep -Eq "warning|error" "$tmp/err" && ok ||
		bad "modal case, $tpl template: $(cat "$tmp/err")"
	pdftotext "$tmp/modal-$tpl/report.pdf" "$tmp/modal.txt"
	! grep -Eq "Steady-state|Frequency response|Response vs|Modal forces|operating" "$tmp/modal.txt" && ok ||
		bad "modal case, $tpl template: a response section in the report"
done
grep -q "A modal analysis" "$tmp/modal.txt" && ok || bad "modal case: no modal summary"
grep -q '"analysis": "modal"' "$tmp/modal-report/results.json" && ! grep -q '"response"' "$tmp/modal-report/results.json" &&
	[ ! -e "$tmp/modal-report/time-response.csv" ] && [ ! -e "$tmp/modal-report/figures/responses.svg" ] && ok ||
	bad "modal case: results.json or files describe a response"
printf 'sections:\n  - type: paragraph\n    text: Driven at ${speed}.\n' >"$tmp/speed.yaml"
"$prog" -q -t "$tmp/speed.yaml" -o "$tmp/modal-speed" "$tmp/modal.yaml" 2>"$tmp/err"
[ $? = 65 ] && grep -qx "$tmp/speed.yaml:2:5: error: placeholder '\${speed}' needs an excitation, and the case has none (expected the section to say when: excited)" "$tmp/err" &&
	[ ! -e "$tmp/modal-speed" ] && ok || bad "modal case, \${speed}: $(cat "$tmp/err")"
# --set: a value of the case changed from the command line, with exact
# diagnostics for a wrong path or value
sed 's/{name: k1, between: \[headstock, bed\], stiffness: 2.0e5}/{name: k1, between: [headstock, bed], stiffness: 4.0e5}/' \
	"$root/cases/lathe.yaml" >"$tmp/lathe-k1.yaml"
"$prog" -q -f json -o "$tmp/set" --set springs.k1.stiffness=4e5 "$root/cases/lathe.yaml" &&
	"$prog" -q -f json -o "$tmp/edited" "$tmp/lathe-k1.yaml" &&
	[ "$(grep '"rad_s"' "$tmp/set/results.json")" = "$(grep '"rad_s"' "$tmp/edited/results.json")" ] &&
	! grep -q '"rad_s": \[29.59' "$tmp/set/results.json" &&
	ok || bad "--set springs.k1.stiffness=4e5 differs from the case file edited to 4e5"

# a shaft of rotations prints rotational units only: no kg (but kg·m²), N/m,
# N s/m, mm, µm or "x positive" in any template's report
for t in "$root"/templates/*.yaml; do
	txt="$tmp/$(basename "$t" .yaml)-torsional-shaft/report.txt"
	left=$(sed 's/kg·m//g; s/N·m//g' "$txt" | grep -E '\bkg\b|N/m\b|N s/m|\bmm\b|µm|x positive|\(m\)|\bm/N' | head -3)
	[ -s "$txt" ] && [ -z "$left" ] && ok || bad "$(basename "$t"): translational units in the shaft's report: $left"
done

# units: {length: in, force: kip, mass: kip s2/in} prints the building in
# inches and kips, with no SI unit left in its report
for t in "$root"/templates/*.yaml; do
	txt="$tmp/$(basename "$t" .yaml)-building-kip-inch/report.txt"
	left=$(grep -E '\bkg\b|N/m\b|N s/m|\bmm\b|µm|√kg|\(m\)|\bm/N|\bN\b' "$txt" | head -3)
	[ -s "$txt" ] && [ -z "$left" ] && grep -q 'M (kip s2/in)' "$txt" && grep -q 'K (kip/in)' "$txt" &&
		grep -q 'x₁ (in)' "$txt" && ok || bad "$(basename "$t"): SI units in the kip-inch report: $left"
done

"$prog" -q --check --set springs.k9.stiffness=1 "$root/cases/lathe.yaml" 2>"$tmp/err"
[ $? = 64 ] && grep -qx "<command line>:1:1: error: --set 'springs.k9.stiffness' names no spring (did you mean 'springs.k1.stiffness'?)" "$tmp/err" &&
	ok || bad "--set unknown spring: $(cat "$tmp/err")"
"$prog" -q --check --set excitation.speed_rpm=fast "$root/cases/lathe.yaml" 2>"$tmp/err"
[ $? = 64 ] && grep -qx "<command line>:1:22: error: --set excitation.speed_rpm: 'fast': not a number (expected a finite decimal number)" "$tmp/err" &&
	ok || bad "--set bad number: $(cat "$tmp/err")"
# the model paragraph says what the model is made of: discs for the shaft,
# a rigid body for the half car, masses along one axis for the lathe
para() { pdftotext "$tmp/report-$1/report.pdf" - | tr '\n' ' ' | grep -o "idealised as [^;]*"; }
for c in torsional-shaft half-car-body lathe; do
	"$prog" -q -f pdf -o "$tmp/report-$c" "$root/cases/$c.yaml" 2>/dev/null || bad "$c did not run"
done
para torsional-shaft | grep -q "as 3 discs joined by torsional springs. Each disc turns about one axis" && ok ||
	bad "shaft: $(para torsional-shaft)"
para half-car-body | grep -q "as 1 rigid body on springs, 2 degrees of freedom in all" && ok ||
	bad "half car: $(para half-car-body)"
para lathe | grep -q "as 6 lumped masses joined by springs. Each mass moves along one axis" && ok || bad "lathe: $(para lathe)"
# --figures: only the figures listed, in the report and as files; one the
# template does not place comes at the end; an unknown name is a usage error
"$prog" -q -f pdf,svg --figures modes,frequency_response -o "$tmp/fig" "$root/cases/quarter-car.yaml" &&
	[ "$(ls "$tmp/fig/figures" | tr '\n' ' ')" = "frequency_response.svg modes.svg " ] &&
	[ "$(pdftotext "$tmp/fig/report.pdf" - | grep -c '^Figure [0-9]')" = 2 ] && ok || bad "--figures: $(ls "$tmp/fig/figures")"
"$prog" -q -f pdf -t paper --figures study -o "$tmp/fig2" "$root/cases/quarter-car.yaml" &&
	pdftotext "$tmp/fig2/report.pdf" - | grep -q '^Figure 1\. Parameter study' && ok || bad "--figures study on paper"
"$prog" -q --figures modes,bogus -o "$tmp/fig3" "$root/cases/lathe.yaml" 2>"$tmp/err"
[ $? = 64 ] && grep -q "^vibreport: error: --figures: unknown figure 'bogus' (expected some of schematic, modes," "$tmp/err" &&
	[ ! -e "$tmp/fig3" ] && ok || bad "--figures bogus: $(cat "$tmp/err")"
# composed display units are printed whole: a rotational stiffness in
# kilogram_force·international_foot/degree (41 bytes), never cut (inside
# its "·" a cut is no UTF-8, and Pango drops the text around it)
cat >"$tmp/units.yaml" <<'YAML'
title: Long composed units
units: {force: kilogram_force, length: international_foot, angle: degree}
masses:
  - {name: d1, kind: rotation, mass: 0.2 kg m2}
  - {name: d2, kind: rotation, mass: 0.4 kg m2}
springs:
  - {name: s1, between: [d1, d2], stiffness: 5000 N m/rad, damping: 0.5 N m s/rad}
  - {name: s2, between: [d2, ground], stiffness: 3000 N m/rad}
damping: {ratio: 0.02}
excitation: {speed: 900 rpm, forces: [{at: d1, amplitude: 20 N m}]}
YAML
"$prog" -q -f pdf -o "$tmp/units" "$tmp/units.yaml" 2>"$tmp/units-err"
code=$?
[ $code = 0 ] && ! grep -qi "pango\|error" "$tmp/units-err" && pdftotext "$tmp/units/report.pdf" - |
	grep -q "rotational stiffness (kilogram_force international_foot/degree)" && ok ||
	bad "composed units cut: exit $code, $(head -c 300 "$tmp/units-err")"
echo "report: $pass passed, $fail failed"
[ "$fail" = 0 ]
