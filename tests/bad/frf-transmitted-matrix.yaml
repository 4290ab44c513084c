title: t
matrices:
  mass: [1]
  stiffness: [[100]]
excitation: {omega: 1, forces: [{at: x1, amplitude: 1}]}
analysis:
  frequency_response: {quantity: transmitted_force}
