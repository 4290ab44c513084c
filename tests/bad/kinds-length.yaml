title: matrices.kinds of the wrong length
matrices:
  kinds: [translation, rotation, rotation]
  mass: [1000, 810]
  stiffness: [[80000, 1000], [1000, 200000]]
