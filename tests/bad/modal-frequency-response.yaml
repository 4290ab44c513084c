title: a modal case that asks for a frequency response
masses:
  - {name: a, mass: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
analysis:
  frequency_response: {from: 1, to: 10}
