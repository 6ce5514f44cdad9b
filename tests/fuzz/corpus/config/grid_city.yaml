# A small grid city: the CI smoke scene (docs/scene-format.md).
sun:
  direction: [0.35, -0.45, 0.82]
  intensity: 1.0
sky:
  intensity: 0.4
generate:
  - type: grid_city
    seed: 7
    blocks_x: 3
    blocks_y: 3
