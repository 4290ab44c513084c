title: t
report:
  autor: A. Engineer
masses: [{name: m, mass: 1}]
springs: [{between: [m, ground], stiffness: 100}]
excitation: {omega: 3, forces: [{at: m, amplitude: 1}]}
