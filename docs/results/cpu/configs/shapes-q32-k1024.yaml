query_size: 32
key_size: 1024
shapes_iterations: 2000
