title: matrices scaled out of range
matrices:
  mass: [1, 2]
  stiffness: [[3, -1], [-1, 1]]
  scale: {mass: 1.0e155, stiffness: 1.0e155}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
