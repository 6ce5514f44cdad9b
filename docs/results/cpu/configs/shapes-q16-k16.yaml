query_size: 16
key_size: 16
