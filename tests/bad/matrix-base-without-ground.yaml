title: bad base, matrix form
matrices:
  mass: [10, 20]
  stiffness: [[3.0e4, -2.0e4], [-2.0e4, 3.0e4]]
excitation:
  omega: 10
  base: {displacement: 0.01}
