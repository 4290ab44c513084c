# The paper's figure set in the paper's order: model, matrices, natural
# frequencies, modal quantities, the six responses, the exploded x1/x4 view,
# conclusions.  Same format as report.yaml.
name: Paper reproduction
page:
  size: A4
  margins: {top: 56, right: 56, bottom: 62, left: 56}
fonts: {family: DejaVu Sans, small: 9, body: 10, heading: 11, title: 16}
sections:
  - type: title
  - type: heading
    text: Discretised model
  - type: figure
    name: schematic
    caption: Discretised model of the ${dof} degrees of freedom.
  - type: table
    name: matrices
  - type: heading
    text: Natural frequencies and modal matrix
  - type: table
    name: frequencies
  - type: figure
    name: modes
    caption: Columns of the modal matrix [X], one panel per mode.
  - type: heading
    when: excited
    text: Modal forces and principal coordinates
  - type: table
    name: modal
  - type: heading
    when: excited
    text: Response vs. time
  - type: figure
    name: responses
    caption: Graph of response vs. time, one panel per mass.
  - type: figure
    name: exploded
    caption: Exploded view of the two most excited masses.
  - type: heading
    text: Results and conclusions
  - type: conclusions
  - type: validation
    text: Validation against the source
  - type: provenance
