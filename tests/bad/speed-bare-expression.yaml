title: a speed written as a bare expression
masses: [{name: m, mass: 1}]
springs: [{name: k, between: [m, ground], stiffness: 1000}]
excitation: {speed: "3000/60", forces: [{at: m, amplitude: 1}]}
