# A single mass whose reference values all hold: --strict must pass.
title: One mass on a spring, with exact reference values
masses: [{name: m, mass: 2}]
springs: [{between: [m, ground], stiffness: 800}]
damping: {ratio: 0.1}
excitation: {omega: 30, forces: [{at: m, amplitude: 3}]}
reference:
  source: closed form
  values:
    - {quantity: natural_frequency, mode: 1, value: 20}
    - {quantity: amplitude, dof: m, value: 2.91715e-3}
