title: indefinite mass
matrices:
  mass: [[1, 2], [2, 1]]
  stiffness: [[2, -1], [-1, 2]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
