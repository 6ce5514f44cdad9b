input_width: 64
input_height: 64
query_size: 2
key_size: 16
