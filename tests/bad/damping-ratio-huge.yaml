title: a damping ratio of 1e160
masses: [{name: a, mass: 1}]
springs: [{between: [a, ground], stiffness: 100}]
damping: {ratio: 1.0e160}
excitation: {omega: 1, forces: [{at: a, amplitude: 1}]}
