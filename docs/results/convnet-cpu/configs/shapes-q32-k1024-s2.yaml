seed: 2
query_size: 32
key_size: 1024
shapes_iterations: 3000
