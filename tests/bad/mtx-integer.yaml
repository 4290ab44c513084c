title: mtx integer
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-integer.mtx}
