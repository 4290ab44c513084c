# yaml-language-server: $schema=../../../docs/case.schema.json
# Every key of the matrix form at once (tests/run-schema.sh; see
# topology.yaml): two supports moved by the floor, a damping matrix from a
# Matrix Market file, scale factors and per-mode damping ratios.
title: Every matrix key
matrices:
  labels: [a, {name: b, label: Upper mass}]
  kinds: [translation, translation]
  mass: [2, 1]
  stiffness: [[3, -1], [-1, 1]]
  damping: {file: matrix-C.mtx}
  scale: {mass: 1000, stiffness: 1e5, damping: 100}
  ground:
    - {name: left, stiffness: [2e5, 0], damping: [100, 0]}
    - {name: right, stiffness: [0, 0]}
damping:
  ratio: [0.02, 0.03]
excitation:
  omega: 20
  base:
    - {support: left, amplitude: 1 mm, phase: 0}
study:
  parameter: excitation.speed_rpm
  values: [100, 200, 300]
analysis:
  frequency_response: {from: 0.5 Hz, to: 30 Hz, points: 200, quantity: accelerance, inputs: [a], outputs: [a, b]}
