title: indefinite stiffness
matrices:
  mass: [1, 1]
  stiffness: [[1, 2], [2, 1]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
