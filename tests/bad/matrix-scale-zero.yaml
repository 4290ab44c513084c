title: zero scale
matrices:
  mass: [1, 1]
  stiffness: [[2, -1], [-1, 2]]
  scale: {stiffness: 0}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
