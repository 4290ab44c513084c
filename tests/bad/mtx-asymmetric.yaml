title: asymmetric mtx
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-asym.mtx}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
