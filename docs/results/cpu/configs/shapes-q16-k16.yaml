input_width: 64
input_height: 64
query_size: 16
key_size: 16
