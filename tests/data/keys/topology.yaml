# yaml-language-server: $schema=../../../docs/case.schema.json
# Every key of the topology form at once (tests/run-schema.sh): the parser
# must accept it and the schema must too, so a key in either that the other
# lacks fails there.  A seat on a cart with a pitching frame, driven by a
# motor's unbalance, a fixed force and the floor's acceleration.
title: Every topology key
description: A cart, a seat and a pitching frame, in millimetres and degrees.
source: tests/run-schema.sh
units:
  length: mm
  angle: degree
  mass: kg
  force: N
  stiffness: N/mm
  damping: N s/mm
  velocity: mm/s
  acceleration: mm/s2
  torque: N mm
  inertia: kg mm2
  rotational_stiffness: N mm/degree
  rotational_damping: N mm s/degree
  angular_velocity: degree/s
  angular_acceleration: degree/s2
  unbalance: g mm
masses:
  - {name: cart, label: Cart, mass: 40 kg}
  - {name: seat, mass: 12, kind: translation}
  - {name: hub, mass: 0.05 kg m2, kind: rotation}
bodies:
  - {name: frame, label: Frame, mass: 80 kg, inertia: 6 kg m2}
springs:
  - {name: k1, between: [cart, ground], stiffness: 2e5 N/m, damping: 300 N s/m}
  - {name: k2, between: [seat, cart], stiffness: 5e4}
  - {name: k3, between: [{body: frame, offset: -0.4 m}, ground], stiffness: 1.5e5 N/m}
  - {name: k4, between: [{body: frame, offset: 0.5 m}, cart], stiffness: 1e5 N/m}
  - {name: kt, between: [hub, ground], stiffness: 800 N m/rad, damping: 0.5 N m s/rad}
damping:
  rayleigh: {alpha: 0.5, beta: 1e-4}
excitation:
  speed: 1500 rpm
  forces:
    - {at: cart, unbalance: 0.002 kg m}
    - {at: Cart, amplitude: 5 N, phase: 30 degree, order: 2}
    - {at: frame, offset: 0.2 m, amplitude: 10 N}
  base:
    - {springs: [k1], acceleration: 0.5 m/s2, phase: 0.1}
    - {springs: [k3], acceleration: 0.5 m/s2}
analysis:
  time: {start: 0.5 s, end: 1 s, samples: 500}
  exploded: [cart, seat]
  frequency_response: {from: 1 Hz, to: 100 Hz, points: 300, scale: linear, quantity: transmitted_force}
  speed_sweep: {from_rpm: 100, to_rpm: 3000, points: 300, margin: 0.15}
  transient:
    duration: 2 s
    samples: 1000
    initial:
      displacement: {seat: 1 mm}
      velocity: {cart: 0.01 m/s}
  measures: {target: seat}
  modes: 5
  csv: all
  allow_cost: false
reference:
  source: closed forms of tests/run-schema.sh
  tolerance: 0.5
  overlay: false
  values:
    - {quantity: mass, row: 1, col: 1, value: 40, note: the cart's mass}
    - {quantity: natural_frequency, mode: 1, value: 30, tolerance: 10}
report:
  project: Schema coverage
  client: CI
  author: vibreport
  checker: run-schema.sh
  revision: A
  date: 2026-12-20
study:
  parameter: springs.k2.stiffness
  values: {from: 2e4, to: 1e5, points: 5, scale: log}
  track: [seat]
