query_size: 1
key_size: 16
