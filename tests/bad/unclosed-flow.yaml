title: flow
masses: [{name: a, mass: 1}
