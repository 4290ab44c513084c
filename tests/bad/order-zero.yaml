title: bad order
masses:
  - {name: a, mass: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
excitation: {omega: 10, forces: [{at: a, amplitude: 1, order: 0}]}
