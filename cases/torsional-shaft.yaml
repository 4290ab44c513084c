# yaml-language-server: $schema=../docs/case.schema.json
title: Free-free torsional shaft, three discs
description: >
  Three discs of inertia J, 2J and J on two shaft lengths of torsional
  stiffness kt, free at both ends (a drive train between its bearings).
  The modes are 0 (the shaft turning as a whole), sqrt(kt/J) (the end discs
  twisting against each other) and sqrt(2 kt/J) (the centre disc against
  both ends). A harmonic torque on the first disc stands for the firing
  pulses of an engine.
source: "W. T. Thomson, Theory of Vibration with Applications, torsional systems (the J, 2J, J shaft)"
masses:
  - {name: d1, label: Drive disc, kind: rotation, mass: 0.2 kg m2}
  - {name: d2, label: Flywheel, kind: rotation, mass: 0.4 kg m2}
  - {name: d3, label: Load disc, kind: rotation, mass: 0.2 kg m2}
springs:
  - {name: s1, between: [d1, d2], stiffness: 5000 N m/rad, damping: 0.5 N m s/rad}
  - {name: s2, between: [d2, d3], stiffness: 5000 N m/rad, damping: 0.5 N m s/rad}
damping: {ratio: 0.02}
excitation:
  speed: 1500 rpm
  forces:
    - {at: d1, amplitude: 20 N m}
analysis:
  frequency_response: {from: 1, to: 60, points: 400}
  transient: {duration: 0.5 s}
reference:
  source: closed form, omega = 0, sqrt(kt/J), sqrt(2 kt/J)
  values:
    - {quantity: natural_frequency, mode: 2, value: 158.11388}
    - {quantity: natural_frequency, mode: 3, value: 223.60680}
