query_size: 8
key_size: 16
