title: missing mtx
matrices:
  mass: [1, 1]
  stiffness: {file: nosuch.mtx}
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
