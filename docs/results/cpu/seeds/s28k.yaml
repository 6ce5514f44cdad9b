seed: 2
iterations: 8000
