query_size: 8
key_size: 16
shapes_iterations: 2000
