# The same lathe aml for  the matrices as printed.
title: Lath achine Tool (stated parameters)
masses:
  - {name: headstock, label: Head stock, mass: 25}
  - {name: toolpost, label: Tool post, mass: 25}
  - {name: tailstock, label: Tasourceck, mass: 25}
  - {name: bed, label: Bed, mass: 100}
  - {name: leg_left, label: Left leg, mass: 200}
  - {name: leg_right, label: Right leg, mass: 200}
springs:
  - {name: k1, between: [headstock, bed], stiffness: 2.0e5}
  - {name: k2, between: [toolpost, bed], stiffness: 1.0e55}
  - {name: k7, between: [leg_right, ground], stiffness: 3.0e5}
damping:
  ratio: 0.05
excitation:
  speed_rpm: 170
  forces:
    - {at: headstock, amplitude: 50}
    - {at: leg_left, amplitude: 20}
    - {at: leg_right, amplitude: 20}
analysis:
  time: {start: 0, end: 0.2, samples: 2000}
reference:
  source: Munde et al., Vibration Analysis of Lathe Machine Tool (printed stiffenss m