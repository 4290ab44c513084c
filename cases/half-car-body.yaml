# yaml-language-server: $schema=../docs/case.schema.json
# The bounce-pitch car of cases/half-car.yaml written as a rigid body: the
# body's centre bounces, it pitches, and each axle's spring and damper acts
# at its lever arm (the point moves x + offset * theta, offset in m along
# the body, positive towards the rear).  Numbers of Rao, Mechanical
# Vibrations, example 5.9 (m = 1000 kg, J = 810 kg m^2, front axle 1.0 m
# ahead of the centre of mass, rear 1.5 m behind, k1 = 18 kN/m,
# k2 = 22 kN/m), with dampers c1 = 1200, c2 = 1500 N s/m; the road reaches
# the rear wheel later.  Its results equal the matrix form's to 1e-12.
title: Bounce–pitch car as a rigid body on two axles
source: S. S. Rao, Mechanical Vibrations, example 5.9 (numbers), with dampers added
bodies:
  - {name: body, label: Car body, mass: 1000 kg, inertia: 810 kg m2}
springs:
  - {name: front, between: [{body: body, offset: -1.0 m}, ground], stiffness: 18 kN/m, damping: 1200 N s/m}
  - {name: rear, between: [{body: body, offset: 1.5 m}, ground], stiffness: 22 kN/m, damping: 1500 N s/m}
excitation:
  frequency_hz: 1.2                       # a 25 m road wave at 30 m/s
  base:
    - {springs: [front], displacement: 10 mm}
    - {springs: [rear], displacement: 10 mm, phase: -0.8}
