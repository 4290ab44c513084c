# yaml-language-server: $schema=../docs/case.schema.json
# A two-storey shear frame (Chopra, Dynamics of Structures, example 10.4 in
# other numbers: m1 = 2 m2, k1 = 2 k2) with no excitation: a modal analysis,
# and the free vibration after the frame is pushed over and released.
title: Two-storey frame released from a pushed-over position
source: A. K. Chopra, Dynamics of Structures, example 10.4 (proportions)
masses:
  - {name: m1, label: First floor, mass: 2000}
  - {name: m2, label: Roof, mass: 1000}
springs:
  - {name: k1, between: [m1, ground], stiffness: 4.0e6}
  - {name: k2, between: [m1, m2], stiffness: 2.0e6}
damping:
  rayleigh: {modes: [1, 2], ratios: [0.03, 0.03]}
analysis:
  transient: {initial: {displacement: {m1: 0.01, m2: 0.02}}}
reference:
  source: closed form, det(K - w^2 M) = 0
  values:
    - {quantity: natural_frequency, mode: 1, value: 31.6227766, note: "sqrt(k2/m2)"}
    - {quantity: natural_frequency, mode: 2, value: 63.2455532, note: "2 sqrt(k2/m2)"}
