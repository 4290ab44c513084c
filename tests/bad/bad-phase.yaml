title: bad case
masses:
  - {name: a, mass: 10}
  - {name: b, mass: 20}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
  - {between: [a, b], stiffness: 2.0e4}
excitation:
  omega: 10
  forces:
    - {at: a, amplitude: 1, phase: 1 kg}
