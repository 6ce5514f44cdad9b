query_size: 4
key_size: 16
shapes_iterations: 2000
