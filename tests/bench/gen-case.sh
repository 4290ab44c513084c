#!/bin/sh
# Write a large benchmark case (not a test fixture).
# usage: tests/bench/gen-case.sh chain|fe N DIR [MODES]
#   chain: N masses in a line, the first on the floor (topology form, YAML)
#   fe:    an FE-like sparse stiffness: a chain plus two random cross-links per
#          DOF (one near, one far), the last DOFs grounded; Matrix Market files
# Writes DIR/KIND-N.yaml (and DIR/KIND-N-{M,K}.mtx); prints the case path.
# MODES, when given, becomes analysis.modes.  Deterministic (awk srand(7)).
set -eu
kind=$1 n=$2 dir=$3 modes=${4:-}
mkdir -p "$dir"
case=$dir/$kind-$n.yaml
{
	echo "title: $kind of $n degrees of freedom (benchmark)"
	if [ "$kind" = chain ]; then
		awk -v n="$n" 'BEGIN { srand(7); print "masses:"
			for (i = 1; i <= n; i++) printf "  - {name: m%d, mass: %.4f}\n", i, 1 + rand()
			print "springs:"
			printf "  - {name: k1, between: [m1, ground], stiffness: %.1f}\n", 1e4 * (1 + rand())
			for (i = 2; i <= n; i++) printf "  - {name: k%d, between: [m%d, m%d], stiffness: %.1f}\n", i, i - 1, i, 1e4 * (1 + rand()) }'
		at=m1
	else
		awk -v n="$n" -v M="$dir/$kind-$n-M.mtx" -v K="$dir/$kind-$n-K.mtx" 'BEGIN { srand(7)
			for (i = 1; i <= n; i++) {
				m[i] = 1 + rand()
				split(i + 1 " " i + 1 + int(rand() * 7) " " i + 20 + int(rand() * 50), l, " ")
				for (t = 1; t <= 3; t++) {
					j = l[t] + 0; k = 1e4 * (1 + rand()); if (j > n) j = i
					d[i] += k
					if (j != i) { d[j] += k; o[j, i] -= k; if (!((j, i) in seen)) { seen[j, i]; nz++; key[nz] = j SUBSEP i } }
				}
			}
			printf "%%%%MatrixMarket matrix coordinate real symmetric\n%d %d %d\n", n, n, n > M
			for (i = 1; i <= n; i++) printf "%d %d %.6f\n", i, i, m[i] > M
			printf "%%%%MatrixMarket matrix coordinate real symmetric\n%d %d %d\n", n, n, n + nz > K
			for (i = 1; i <= n; i++) printf "%d %d %.6f\n", i, i, d[i] > K
			for (e = 1; e <= nz; e++) { split(key[e], ij, SUBSEP); printf "%d %d %.6f\n", ij[1], ij[2], o[ij[1], ij[2]] > K } }'
		echo "matrices:"
		echo "  mass: {file: $kind-$n-M.mtx}"
		echo "  stiffness: {file: $kind-$n-K.mtx}"
		at=x1
	fi
	echo "damping: {ratio: 0.02}"
	echo "excitation:"
	echo "  speed_rpm: 600"
	echo "  forces: [{at: $at, amplitude: 10}]"
	[ -z "$modes" ] || printf 'analysis:\n  modes: %s\n' "$modes"
} >"$case"
echo "$case"
