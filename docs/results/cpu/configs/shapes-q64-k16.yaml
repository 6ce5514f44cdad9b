query_size: 64
key_size: 16
shapes_iterations: 2000
