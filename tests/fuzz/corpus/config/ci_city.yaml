# A small city on a 3 x 3 grid road graph, for CI smoke runs.
generate:
  - type: city
    graph: grid
    grid_nx: 3
    grid_ny: 3
    grid_spacing_m: 110
    seed: 7
