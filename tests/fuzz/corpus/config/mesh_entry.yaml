meshes:
  - path: missing.obj
    class: building
    label_rules:
      - match: "roof*"
        class: road
    up: y
    scale: 2
    translate: [1, 2, 3]
    rotate_deg: [0, 90, 0]
