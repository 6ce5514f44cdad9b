query_size: 64
key_size: 16
