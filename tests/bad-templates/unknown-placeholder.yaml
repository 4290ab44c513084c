sections:
  - type: paragraph
    text: The model has ${masses} masses.
