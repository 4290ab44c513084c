title: t
report:
  date: 2026-02-30
masses: [{name: m, mass: 1}]
springs: [{between: [m, ground], stiffness: 100}]
excitation: {omega: 3, forces: [{at: m, amplitude: 1}]}
