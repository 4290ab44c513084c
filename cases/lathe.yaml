# The same lathe assembled from the parameters the paper states (m1..m6, k1..k7)
# rather than from its printed stiffness matrix.
#
# Why the frequencies differ from the paper's: the printed K44 is 20e5 N/m, the
# sum of all seven springs, but the bed (x4) is attached only to k1..k5, so the
# assembled K44 is k1+k2+k3+k4+k5 = 14e5 N/m.  Every other printed entry agrees
# with the springs below.  See cases/lathe-paper.yaml for the matrices as printed.
title: Lathe machine tool, assembled from the stated springs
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
    - {at: leg_left, amplitude: 20}
    - {at: leg_right, amplitude: 20}
analysis:
  time: {start: 0, end: 0.2, samples: 2000}
