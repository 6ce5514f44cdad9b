query_size: 2
key_size: 16
