title: t
matrices:
  mass: [1]
  stiffness: [[1]]
  ground: []
excitation: {omega: 1, base: {displacement: 0.01}}
