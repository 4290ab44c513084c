title: asymmetric stiffness
matrices:
  mass: [1, 1]
  stiffness: [[2, -1], [-1.5, 2]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
