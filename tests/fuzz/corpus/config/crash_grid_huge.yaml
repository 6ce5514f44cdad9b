world:
  grid: [1e300, 2, 80]
