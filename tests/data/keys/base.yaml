# yaml-language-server: $schema=../../../docs/case.schema.json
# The one-floor forms of base motion (tests/run-schema.sh; see
# topology.yaml): the floor's velocity under a single mass.
title: One floor moving
masses: [{name: m, mass: 10}]
springs: [{between: [m, ground], stiffness: 1e4, damping: 20}]
excitation:
  frequency_hz: 3
  base: {velocity: 0.01 m/s, phase: 0.2}
