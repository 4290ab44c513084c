title: mtx extra
matrices:
  mass: [1, 1]
  stiffness: {file: mtx-extra.mtx}
