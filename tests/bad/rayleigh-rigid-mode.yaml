title: free pair
masses: [{name: a, mass: 1}, {name: b, mass: 1}]
springs: [{between: [a, b], stiffness: 100}]
damping: {rayleigh: {modes: [1, 2], ratios: [0.02, 0.02]}}
