# The full engineering report (the default template).
# page: size A4 or Letter; margins in pt.  fonts: one family, four sizes in pt.
# sections, in order (headings are numbered as they appear); type is one of title, heading, paragraph, figure, table,
# conclusions, measures (the precautionary measures in plain words, with its
# text as heading), validation (the comparison with the case's reference values,
# with its text as heading; nothing when the case has none), provenance, pagebreak.  Paragraphs and headings may use
# ${placeholders}: title, description, source, case, dof, idealisation, springs, omega,
# speed (rpm for a speed given in rpm, else Hz), speed_rpm, frequency_hz, zeta, largest, largest_amplitude, lowest_frequency,
# highest_frequency, nearest_mode, nearest_frequency, margin, rigid_modes.
# when: excited | modal (default always) keeps a section to cases with an
# excitation, or to modal analyses (no excitation: no response to show, and the
# placeholders that read it, omega to method, are refused there).
name: Engineering report
page:
  size: A4
  margins: {top: 56, right: 56, bottom: 62, left: 56}
fonts: {family: DejaVu Sans, small: 9, body: 10, heading: 11, title: 16}
sections:
  - type: title
  - type: heading
    text: Model
  - type: paragraph
    when: excited
    text: >-
      The machine is idealised as ${idealisation}; damping is modal with ratio ζ = ${zeta} unless the case
      adds dashpots. It is driven harmonically at ${speed} (ω = ${omega} rad/s).
  - type: paragraph
    when: modal
    text: >-
      The machine is idealised as ${idealisation}; damping is modal with ratio ζ = ${zeta} unless the case
      adds dashpots. The case gives no excitation: this is a modal analysis.
  - type: figure
    name: schematic
    caption: The lumped-mass model drawn from the case file.
  - type: table
    name: model
  - type: table
    name: matrices
  - type: heading
    text: Natural frequencies and modes
  - type: paragraph
    text: >-
      The generalized eigenproblem Kφ = ω²Mφ gives natural frequencies from
      ${lowest_frequency} to ${highest_frequency} rad/s. Modes are normalised so that
      ΦᵀMΦ = I.
  - type: table
    name: frequencies
  - type: figure
    name: modes
  - type: heading
    when: excited
    text: Steady-state response
  - type: paragraph
    when: excited
    text: >-
      Modal superposition gives the generalized forces Q = ΦᵀF and the modal
      amplitudes below; the reported response is ${method}. The largest
      amplitude is ${largest_amplitude} at ${largest}.
  - type: table
    name: modal
  - type: table
    name: amplitudes
  - type: figure
    name: responses
  - type: figure
    name: exploded
  - type: heading
    when: excited
    text: Frequency response and run-up
  - type: paragraph
    when: excited
    text: >-
      How the response changes with the forcing frequency, and what a run-up from
      standstill to the operating speed passes through.
  - type: figure
    name: frequency_response
  - type: figure
    name: speed_sweep
  - type: figure
    name: critical_speed_map
  - type: table
    name: critical_speeds
  - type: table
    name: damping
  - type: heading
    when: excited
    text: Sudden-onset transient
  - type: heading
    when: modal
    text: Free vibration
  - type: figure
    name: transient
  - type: table
    name: transient
  - type: heading
    text: Parameter study
  - type: figure
    name: study
  - type: table
    name: study
  - type: measures
    text: Precautionary measures
  - type: table
    name: measures
  - type: table
    name: sensitivity
  - type: heading
    text: Conclusions
  - type: conclusions
  - type: validation
    text: Validation against the source
  - type: heading
    text: Numerical checks and provenance
  - type: table
    name: checks
  - type: provenance
