title: bad order
masses:
  - {name: a, mass: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
excitation:
  omega: 10
  forces:
    - {at: a, amplitude: 1, order: 2}
    - {at: a, amplitude: 1, order: 3}
    - {at: a, amplitude: 1, order: 4}
    - {at: a, amplitude: 1, order: 5}
    - {at: a, amplitude: 1, order: 6}
    - {at: a, amplitude: 1, order: 7}
    - {at: a, amplitude: 1, order: 8}
    - {at: a, amplitude: 1, order: 9}
    - {at: a, amplitude: 1, order: 10}
