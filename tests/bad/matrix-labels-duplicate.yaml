title: duplicate labels
matrices:
  labels: [p, p]
  mass: [1, 1]
  stiffness: [[2, -1], [-1, 2]]
excitation: {omega: 1, forces: [{at: p, amplitude: 1}]}
