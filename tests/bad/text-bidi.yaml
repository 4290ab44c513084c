title: "Report \u202Efdp.exe"
masses: [{name: a, mass: 5}]
springs: [{between: [a, ground], stiffness: 100}]
