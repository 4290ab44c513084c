title: asymmetric damping
matrices:
  mass: [1, 1]
  stiffness: [[2, -1], [-1, 2]]
  damping: [[1, 0.5], [0, 1]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
