title: x
masses: [{name: a, mass: 1}]
springs: [{between: [a, ground], stiffness: 100}]
excitation: {omega: 5, forces: [{at: a, amplitude: 1}]}
analysis: {frequency_response: {inputs: [a, a]}}
