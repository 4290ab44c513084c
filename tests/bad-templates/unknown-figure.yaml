page: {size: A4}
sections:
  - type: title
  - type: figure
    name: modeshapes
