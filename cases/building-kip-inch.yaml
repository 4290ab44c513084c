# yaml-language-server: $schema=../docs/case.schema.json
# A three-storey shear building in US customary units, as structural
# dynamics texts (Clough & Penzien; Chopra) write it: storey masses in
# kip s^2/in, storey stiffnesses in kip/in, a harmonic force on the roof in
# kip.  The values are converted to SI when read (udunits2); the units:
# block makes the report print inches and kips again, while results.json
# stays SI.  test-units checks the same frame in SI against this one.
title: Three-storey shear building in kip-inch units
units: {length: in, force: kip, mass: kip s2/in}
masses:
  - {name: roof, label: Roof, mass: 1.0 kip s2/in}
  - {name: floor2, label: Second floor, mass: 1.5 kip s2/in}
  - {name: floor1, label: First floor, mass: 2.0 kip s2/in}
springs:
  - {name: storey3, between: [roof, floor2], stiffness: 600 kip/in}
  - {name: storey2, between: [floor2, floor1], stiffness: 1200 kip/in}
  - {name: storey1, between: [floor1, ground], stiffness: 1800 kip/in}
damping: {ratio: 0.05}
excitation:
  speed: 2 Hz
  forces:
    - {at: roof, amplitude: 10 kip}
analysis:
  frequency_response: {from: 0.5, to: 10, points: 400}
