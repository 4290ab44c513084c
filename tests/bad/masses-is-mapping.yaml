title: bad case
masses: {a: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
  - {between: [a, b], stiffness: 2.0e4}
excitation:
  omega: 10
  forces:
    - {at: a, amplitude: 1}
