title: a row that is a number
matrices:
  mass: [1, 1]
  stiffness: [[2, -1], 3]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
