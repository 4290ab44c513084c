title: complex mtx
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-complex.mtx}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
