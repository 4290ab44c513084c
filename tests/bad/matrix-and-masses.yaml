title: both forms
masses: [{name: a, mass: 1}]
springs: [{between: [a, ground], stiffness: 1}]
matrices:
  mass: [1]
  stiffness: [[1]]
excitation: {omega: 2, forces: [{at: a, amplitude: 1}]}
