title: no masses
masses: []
springs: []
excitation: {omega: 1, forces: [{at: a, amplitude: 1}]}
