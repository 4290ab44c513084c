title: a unit raised to a power udunits2 would wrap
masses: [{name: m, mass: 1 kg m^4294967296}]
springs: [{name: k, between: [m, ground], stiffness: 1000}]
