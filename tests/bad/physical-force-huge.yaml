title: a force of 1e300 N
masses: [{name: a, mass: 1}]
springs: [{between: [a, ground], stiffness: 100}]
excitation: {omega: 1, forces: [{at: a, amplitude: 1.0e300}]}
