query_size: 32
key_size: 16
shapes_iterations: 2000
