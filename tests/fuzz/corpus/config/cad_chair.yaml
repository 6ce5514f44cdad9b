# A single CAD object: instance 3 of the procedural chair, on the unit sphere at the origin.
sun: {direction: [0.4, -0.6, 0.7]}
generate:
  - type: cad_model
    class: chair
    instance: 3
    seed: 0
