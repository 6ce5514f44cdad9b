query_size: 4
key_size: 16
