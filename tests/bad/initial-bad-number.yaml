title: bad initial state
masses:
  - {name: a, mass: 10}
  - {name: b, mass: 20}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
  - {between: [a, b], stiffness: 2.0e4}
analysis:
  transient: {initial: {displacement: {b: 1 cm/s}}}
