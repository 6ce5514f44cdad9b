seed: 1
query_size: 32
key_size: 256
shapes_iterations: 3000
