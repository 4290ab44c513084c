title: overflow after scaling
matrices:
  mass: [1, 1]
  stiffness: [[2e300, -1], [-1, 2]]
  scale: {stiffness: 1e10}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
