title: bad study
masses:
  - {name: a, mass: 10}
  - {name: b, mass: 20}
springs:
  - {name: k1, between: [a, ground], stiffness: 1.0e4}
  - {name: k2, between: [a, b], stiffness: 2.0e4}
excitation: {omega: 10, forces: [{at: a, amplitude: 1}]}
study:
  parameter: forces[3].amplitude
  values: [1, 2]
