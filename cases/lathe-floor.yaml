# yaml-language-server: $schema=../docs/case.schema.json
# The lathe of cases/lathe.yaml with the legs' forcing modelled as what the
# paper says it is: floor vibration. The floor moves 66.7 um (20 N / k6), so
# the legs' springs push with k6 * y = 20 N, as the 20 N leg forces of
# cases/lathe.yaml do.  Undamped the two cases give the same response; the
# 5 % modal damping acts on the motion relative to the floor, so here the
# moving floor also pushes through it and the responses differ.
title: Lathe machine tool on a vibrating floor
description: >
  Head stock, tool post and tail stock on the bed; the bed on two legs; the legs
  on the floor.  Motor at 1750 rpm on the head stock, floor vibration at the legs.
source: Munde et al., Vibration Analysis of Lathe Machine Tool (stated parameters)
masses:
  - {name: headstock, label: Head stock, mass: 50}
  - {name: toolpost, label: Tool post, mass: 25}
  - {name: tailstock, label: Tail stock, mass: 25}
  - {name: bed, label: Bed, mass: 100}
  - {name: leg_left, label: Left leg, mass: 200}
  - {name: leg_right, label: Right leg, mass: 200}
springs:
  - {name: k1, between: [headstock, bed], stiffness: 2.0e5}
  - {name: k2, between: [toolpost, bed], stiffness: 1.0e5}
  - {name: k3, between: [tailstock, bed], stiffness: 1.0e5}
  - {name: k4, between: [bed, leg_left], stiffness: 5.0e5}
  - {name: k5, between: [bed, leg_right], stiffness: 5.0e5}
  - {name: k6, between: [leg_left, ground], stiffness: 3.0e5}
  - {name: k7, between: [leg_right, ground], stiffness: 3.0e5}
damping:
  ratio: 0.05
excitation:
  speed_rpm: 1750
  forces:
    - {at: headstock, amplitude: 50}
  base: {amplitude: 6.6666666666666667e-5}   # m, floor displacement under k6 and k7
analysis:
  time: {start: 0, end: 0.2, samples: 2000}
