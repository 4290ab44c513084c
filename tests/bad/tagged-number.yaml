title: a mass tagged as text
masses: [{name: a, mass: !!str 5}]
springs: [{between: [a, ground], stiffness: 100}]
