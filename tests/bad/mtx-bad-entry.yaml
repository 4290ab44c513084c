title: bad entry
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-badentry.mtx}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
