title: mtx trailing
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-trailing.mtx}
