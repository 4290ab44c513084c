title: bad case
masses:
  - {name: a, mass: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
excitation:
  omega: 10
  forces: [{at: a, amplitude: 1}]
analysis:
  csv: every
