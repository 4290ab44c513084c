title: crlf
masses:
  - {name: a, mass: -1}
springs: []
excitation: {omega: 1, forces: [{at: a, amplitude: 1}]}
