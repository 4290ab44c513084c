title: t
masses: [{name: m, mass: 2}]
springs: [{between: [m, ground], stiffness: 800}]
excitation: {omega: 15, forces: [{at: m, amplitude: 3}]}
analysis: {frequency_response: {quantity: velocty}}
