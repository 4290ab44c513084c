# yaml-language-server: $schema=../docs/case.schema.json
# The quarter car (Gillespie, Fundamentals of Vehicle Dynamics, ch. 5): body
# on the suspension over the wheel on its tyre, the road given as the
# vertical velocity the tyre sees (0.094 m/s at 1.5 Hz: 10 mm of road
# displacement), with a study of the suspension damper.
title: Quarter car on a wavy road, damper study
source: T. D. Gillespie, Fundamentals of Vehicle Dynamics (SAE, 1992), ch. 5 (typical passenger-car values)
masses:
  - {name: body, label: Body, mass: 250}
  - {name: wheel, label: Wheel, mass: 40}
springs:
  - {name: suspension, between: [body, wheel], stiffness: 16000, damping: 1000}
  - {name: tyre, between: [wheel, ground], stiffness: 160000}
excitation:
  frequency_hz: 1.5
  base: [{springs: [tyre], velocity: 0.0942}]
analysis:
  frequency_response: {from: 0.2, to: 30}
study:
  parameter: springs.suspension.damping
  values: {from: 300, to: 4000, points: 25}
  track: [body, wheel]
