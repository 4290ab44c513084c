# Valid but risky: an ill-conditioned mass matrix and forcing 0.02 % from a
# natural frequency. Both must be warned about, on stderr and in the report.
title: near resonance and a badly scaled mass matrix
matrices:
  mass: [[1.0e-6, 0], [0, 1.0e6]]
  stiffness: [[2, -1], [-1, 2]]
damping: {ratio: 0.01}
excitation: {omega: 1414.5, forces: [{at: x1, amplitude: 1}]}
