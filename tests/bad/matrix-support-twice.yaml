title: bad base, matrix form
matrices:
  mass: [10, 20]
  stiffness: [[3.0e4, -2.0e4], [-2.0e4, 3.0e4]]
  ground: [{name: left, stiffness: [1.0e4, 0]}, {name: right, stiffness: [0, 1.0e4]}]
excitation:
  omega: 10
  base: [{support: left, displacement: 0.01}, {support: left, displacement: 0.02}]
