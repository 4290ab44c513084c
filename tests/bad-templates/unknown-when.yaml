sections:
  - type: title
  - type: heading
    when: forced
    text: Response
