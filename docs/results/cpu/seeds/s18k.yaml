seed: 1
iterations: 8000
