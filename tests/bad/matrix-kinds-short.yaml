# yaml-language-server: $schema=../docs/case.schema.json
# A bounce-pitch car in matrix form on a road that reaches the rear wheel
# later: each axle is its own support (matrices.ground), pushing bounce and
# pitch with its own stiffness and damping vectors.  Numbers of Rao,
# Mechanical Vibrations, example 5.9 (m = 1000 kg, J = 810 kg m^2, front axle
# l1 = 1.0 m ahead of the centre of mass, rear l2 = 1.5 m behind,
# k1 = 18 kN/m, k2 = 22 kN/m), with dampers c1 = 1200, c2 = 1500 N s/m.
# The pitch DOF is a rotation (matrices.kinds): the report prints it in
# mrad.  cases/half-car-body.yaml is the same car as a rigid body.
title: a matrix case whose kinds list is one short
source: S. S. Rao, Mechanical Vibrations, example 5.9 (numbers), with dampers added
matrices:
  labels: [{name: bounce, label: Body bounce}, {name: pitch, label: Body pitch}]
  kinds: [translation]
  mass: [1000, 810]
  # K = [[k1 + k2, -k1 l1 + k2 l2], [-k1 l1 + k2 l2, k1 l1^2 + k2 l2^2]], C likewise
  stiffness: [[40000, 15000], [15000, 67500]]
  damping: [[2700, 1050], [1050, 4575]]
  ground:                                 # per metre (per m/s) of each axle's road motion
    - {name: front, stiffness: [18000, -18000], damping: [1200, -1200]}
    - {name: rear, stiffness: [22000, 33000], damping: [1500, 2250]}
excitation:
  frequency_hz: 1.2                       # a 25 m road wave at 30 m/s
  base:
    - {support: front, displacement: 0.01}
    - {support: rear, displacement: 0.01, phase: -0.8}
