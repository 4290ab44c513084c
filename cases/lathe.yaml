# yaml-language-server: $schema=../docs/case.schema.json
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
reference:
  source: Munde et al., Vibration Analysis of Lathe Machine Tool (printed stiffness matrix)
  tolerance: 1.0e-3
  values:
    # the printed stiffness matrix, N/m (printed as K x 10^5)
    - {quantity: stiffness, row: 1, col: 1, value: 2.0e5}
    - {quantity: stiffness, row: 1, col: 2, value: 0}
    - {quantity: stiffness, row: 1, col: 3, value: 0}
    - {quantity: stiffness, row: 1, col: 4, value: -2.0e5}
    - {quantity: stiffness, row: 1, col: 5, value: 0}
    - {quantity: stiffness, row: 1, col: 6, value: 0}
    - {quantity: stiffness, row: 2, col: 1, value: 0}
    - {quantity: stiffness, row: 2, col: 2, value: 1.0e5}
    - {quantity: stiffness, row: 2, col: 3, value: 0}
    - {quantity: stiffness, row: 2, col: 4, value: -1.0e5}
    - {quantity: stiffness, row: 2, col: 5, value: 0}
    - {quantity: stiffness, row: 2, col: 6, value: 0}
    - {quantity: stiffness, row: 3, col: 1, value: 0}
    - {quantity: stiffness, row: 3, col: 2, value: 0}
    - {quantity: stiffness, row: 3, col: 3, value: 1.0e5}
    - {quantity: stiffness, row: 3, col: 4, value: -1.0e5}
    - {quantity: stiffness, row: 3, col: 5, value: 0}
    - {quantity: stiffness, row: 3, col: 6, value: 0}
    - {quantity: stiffness, row: 4, col: 1, value: -2.0e5}
    - {quantity: stiffness, row: 4, col: 2, value: -1.0e5}
    - {quantity: stiffness, row: 4, col: 3, value: -1.0e5}
    - {quantity: stiffness, row: 4, col: 4, value: 20.0e5, note: "printed 20 x 10^5"}
    - {quantity: stiffness, row: 4, col: 5, value: -5.0e5}
    - {quantity: stiffness, row: 4, col: 6, value: -5.0e5}
    - {quantity: stiffness, row: 5, col: 1, value: 0}
    - {quantity: stiffness, row: 5, col: 2, value: 0}
    - {quantity: stiffness, row: 5, col: 3, value: 0}
    - {quantity: stiffness, row: 5, col: 4, value: -5.0e5}
    - {quantity: stiffness, row: 5, col: 5, value: 8.0e5}
    - {quantity: stiffness, row: 5, col: 6, value: 0}
    - {quantity: stiffness, row: 6, col: 1, value: 0}
    - {quantity: stiffness, row: 6, col: 2, value: 0}
    - {quantity: stiffness, row: 6, col: 3, value: 0}
    - {quantity: stiffness, row: 6, col: 4, value: -5.0e5}
    - {quantity: stiffness, row: 6, col: 5, value: 0}
    - {quantity: stiffness, row: 6, col: 6, value: 8.0e5}
    # the printed frequencies follow from the printed K, not from these springs
    - {quantity: natural_frequency, mode: 1, value: 41.8694, tolerance: 1.0e-5, note: "follows from the printed K44 = 20e5, not from the springs"}
    - {quantity: natural_frequency, mode: 2, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 3, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 4, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 5, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 6, value: 149.1541, tolerance: 1.0e-5, note: "follows from the printed K44 = 20e5, not from the springs"}
