title: "red \e[31malert"
masses: [{name: a, mass: 5}]
springs: [{between: [a, ground], stiffness: 100}]
