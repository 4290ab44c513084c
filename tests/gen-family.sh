#!/bin/sh
# Write the family of models the report must lay out cleanly:
# 1, 2, 3, 6, 12, 15, 30, 200 and 2000 DOF; topology and matrix form;
# modal damping and dashpots; base excitation; a rigid-body mode; a
# degenerate group; a DOF an absorber cancels; a coupled mass matrix;
# the deliverable's front matter.  usage: gen-family.sh DIR
# Prints the case paths.  Deterministic.
set -eu
dir=$1
mkdir -p "$dir"

# one mass on a spring (Rao, Mechanical Vibrations, ex. 3.1-like)
cat >"$dir/f01-one-mass.yaml" <<'Y'
title: One mass on a spring
masses: [{name: m, label: Machine, mass: 2}]
springs: [{name: k, between: [m, ground], stiffness: 800}]
damping: {ratio: 0.1}
excitation: {omega: 30, forces: [{at: m, amplitude: 3}]}
Y

# Frahm absorber tuned to the forcing: the main mass stands still
cat >"$dir/f02-absorber.yaml" <<'Y'
title: Machine with a tuned vibration absorber
description: The absorber is tuned to the forcing frequency, so the machine itself barely moves.
masses:
  - {name: main, label: Machine, mass: 10}
  - {name: abs, label: Absorber, mass: 0.5}
springs:
  - {name: k1, between: [main, ground], stiffness: 4.0e4}
  - {name: ka, between: [main, abs], stiffness: 1800}
damping: {ratio: 0}
excitation:
  omega: 60
  forces: [{at: main, amplitude: 10}]
Y

# three free-floating masses with dashpots: a rigid-body mode
cat >"$dir/f03-free-free.yaml" <<'Y'
title: Three masses floating free, with dashpots
masses:
  - {name: a, mass: 1}
  - {name: b, mass: 2}
  - {name: c, mass: 1}
springs:
  - {name: k1, between: [a, b], stiffness: 1000, damping: 2}
  - {name: k2, between: [b, c], stiffness: 1000, damping: 2}
damping: {ratio: 0.02}
excitation:
  speed_rpm: 300
  forces: [{at: a, amplitude: 1}]
Y

# a consistent (non-diagonal) mass matrix: the schematic marks the coupling
cat >"$dir/f04-coupled-mass.yaml" <<'Y'
title: Two-bar link with a consistent mass matrix (coupled inertia)
matrices:
  labels: [x_a, x_b, x_c]
  mass:
    - [2.0, 0.5, 0]
    - [0.5, 2.0, 0.5]
    - [0, 0.5, 1.0]
  stiffness:
    - [2000, -1000, 0]
    - [-1000, 2000, -1000]
    - [0, -1000, 1000]
damping: {ratio: 0.03}
excitation:
  frequency_hz: 3
  forces: [{at: x_c, amplitude: 5}]
Y

# the lathe's six masses with the deliverable's front matter (report: block)
cat >"$dir/f06-front-matter.yaml" <<'Y'
title: Lathe on its legs, with the deliverable's front matter
report:
  project: Spindle vibration survey, line 3
  client: Example Machine Works Ltd.
  author: A. Engineer
  checker: B. Reviewer
  revision: B
  date: 2026-12-01
masses:
  - {name: headstock, label: Head stock, mass: 50}
  - {name: toolpost, label: Tool post, mass: 25}
  - {name: tailstock, label: Tail stock, mass: 25}
  - {name: bed, label: Bed, mass: 100}
  - {name: leg_left, label: Left leg, mass: 200}
  - {name: leg_right, label: Right leg, mass: 200}
springs:
  - {name: k1, between: [headstock, bed], stiffness: 2.0e5}
  - {name: k2, between: [toolpost, bed], stiffness: 1.0e5}
  - {name: k3, between: [tailstock, bed], stiffness: 1.0e5}
  - {name: k4, between: [bed, leg_left], stiffness: 5.0e5}
  - {name: k5, between: [bed, leg_right], stiffness: 5.0e5}
  - {name: k6, between: [leg_left, ground], stiffness: 3.0e5}
  - {name: k7, between: [leg_right, ground], stiffness: 3.0e5}
damping: {ratio: 0.05}
excitation:
  speed_rpm: 1750
  forces: [{at: headstock, amplitude: 50}]
Y

# a kip-inch-like building in matrix form (shear building, 12 storeys), base excitation
awk 'BEGIN {
	n = 12
	print "title: Twelve-storey shear building on a shaking ground (matrix form)"
	print "matrices:"
	printf "  labels: ["; for (i = 1; i <= n; i++) printf("%sfloor_%d", (i > 1 ? ", " : ""), i); print "]"
	printf "  mass: ["; for (i = 1; i <= n; i++) printf("%s%g", (i > 1 ? ", " : ""), 2.0e5); print "]"
	print "  stiffness:"
	for (i = 1; i <= n; i++) {
		printf "    - ["
		for (j = 1; j <= n; j++) {
			v = 0
			if (i == j) v = (i < n) ? 2 : 1
			if (j == i + 1 || j == i - 1) v = -1
			printf("%s%g", (j > 1 ? ", " : ""), v)
		}
		print "]"
	}
	print "  scale: {stiffness: 4.0e8}"
	print "  ground: row_sums   # a shear building: every storey spring is a translation"
	print "damping: {ratio: 0.05}"
	print "excitation:"
	print "  omega: 10"
	print "  base: {amplitude: 0.01}"
}' >"$dir/f12-building.yaml"

# a star: one hub and 14 identical legs -> a 13-fold degenerate group
awk 'BEGIN {
	print "title: Hub on fourteen identical legs (a degenerate group)"
	print "masses:"
	print "  - {name: hub, label: Hub, mass: 20}"
	for (i = 1; i <= 14; i++) printf "  - {name: leg%d, mass: 1.5}\n", i
	print "springs:"
	for (i = 1; i <= 14; i++) {
		printf "  - {name: s%d, between: [hub, leg%d], stiffness: 2.0e4}\n", i, i
		printf "  - {name: g%d, between: [leg%d, ground], stiffness: 5.0e4}\n", i, i
	}
	print "damping: {ratio: 0.03}"
	print "excitation:"
	print "  speed_rpm: 900"
	print "  forces: [{at: hub, amplitude: 100}]"
}' >"$dir/f15-star.yaml"

# chains in topology form: 30 with dashpots, 200 plain
chain() { # n dashpot file
	awk -v n="$1" -v c="$2" 'BEGIN {
		printf "title: Chain of %d masses%s\n", n, c ? " with dashpots" : ""
		print "masses:"
		for (i = 1; i <= n; i++) printf "  - {name: m%d, mass: %.3f}\n", i, 1 + 0.5 * sin(i)
		print "springs:"
		printf "  - {name: k1, between: [m1, ground], stiffness: 2.0e4%s}\n", c ? ", damping: 4" : ""
		for (i = 2; i <= n; i++)
			printf "  - {name: k%d, between: [m%d, m%d], stiffness: %.1f%s}\n", i, i - 1, i, 1.0e4 * (1.5 + 0.5 * cos(i)), c ? ", damping: 4" : ""
		print "damping: {ratio: 0.02}"
		print "excitation:"
		print "  speed_rpm: 600"
		printf "  forces: [{at: m%d, amplitude: 10}]\n", n
	}' >"$3"
}
chain 30 1 "$dir/f30-chain-dashpots.yaml"
chain 200 0 "$dir/f200-chain.yaml"

# a 2000-DOF FE-like export in Matrix Market files (the benchmark's
# generator), its lowest 30 modes
sh "$(dirname "$0")/bench/gen-case.sh" fe 2000 "$dir" 30 >/dev/null
mv "$dir/fe-2000.yaml" "$dir/f2000-fe.yaml"
ls "$dir"/f*.yaml
