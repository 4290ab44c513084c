title: a label two masses share, used as a reference
masses:
  - {name: a, label: Floor, mass: 2}
  - {name: b, label: Floor, mass: 3}
springs:
  - {between: [a, ground], stiffness: 1000}
  - {between: [a, b], stiffness: 1000}
excitation:
  omega: 5
  forces:
    - {at: Floor, amplitude: 1}
