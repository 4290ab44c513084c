title: mass and stiffness of different sizes
matrices:
  mass: [1, 1, 1]
  stiffness: [[2, -1], [-1, 2]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
