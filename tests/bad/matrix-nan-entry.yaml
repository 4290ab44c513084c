title: NaN in a matrix
matrices:
  mass: [1, 1]
  stiffness: [[2, .nan], [-1, 2]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
