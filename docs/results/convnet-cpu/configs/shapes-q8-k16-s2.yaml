seed: 2
query_size: 8
key_size: 16
shapes_iterations: 3000
