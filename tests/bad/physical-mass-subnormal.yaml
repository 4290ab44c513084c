title: a subnormal mass (reported as a zero frequency before)
masses: [{name: a, mass: 1.0e-310}]
springs: [{between: [a, ground], stiffness: 1}]
