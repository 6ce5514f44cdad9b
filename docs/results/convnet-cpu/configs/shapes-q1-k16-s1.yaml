seed: 1
query_size: 1
key_size: 16
shapes_iterations: 3000
