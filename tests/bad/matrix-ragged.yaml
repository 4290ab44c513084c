title: ragged stiffness
matrices:
  mass: [1, 1]
  stiffness: [[2, -1], [-1]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
