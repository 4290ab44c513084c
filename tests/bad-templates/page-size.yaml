page: {size: A3}
sections:
  - type: title
