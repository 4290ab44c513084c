title: short mtx
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-short.mtx}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
