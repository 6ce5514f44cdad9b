generate:
  - type: grid_city
    blocks_x: 1
    blocks_y: 1
    detail: 1
