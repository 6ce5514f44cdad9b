input_width: 64
input_height: 64
query_size: 8
key_size: 16
