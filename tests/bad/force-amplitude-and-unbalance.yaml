title: t
masses: [{name: m, mass: 1}]
springs: [{between: [m, ground], stiffness: 100}]
excitation:
  omega: 3
  forces: [{at: m, amplitude: 1, unbalance: 0.01}]
