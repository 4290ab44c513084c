title: bad base
masses:
  - {name: a, mass: 10}
  - {name: b, mass: 20}
springs:
  - {name: k1, between: [a, ground], stiffness: 1.0e4}
  - {name: k2, between: [a, b], stiffness: 2.0e4}
  - {name: k3, between: [b, ground], stiffness: 1.0e4}
excitation:
  omega: 10
  base: [{springs: [k2], displacement: 0.01}]
