# The default city: built around the reference AirSim-MAP road graph (107 edges, three regions).
generate:
  - type: city
    graph: reference
    seed: 2019
