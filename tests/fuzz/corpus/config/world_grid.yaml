seed: 3
case: mrms
world:
  graph: grid
  grid: [3, 2, 80]
  city_detail: 2
edges:
  split: train
