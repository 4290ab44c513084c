title: bad case
masses:
  - {name: a, mass: 10}
  - {name: b, mass: 20}
springs: {between: [a, b]}
excitation:
  omega: 10
  forces:
    - {at: a, amplitude: 1}
