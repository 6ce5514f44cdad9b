query_size: 32
key_size: 16
