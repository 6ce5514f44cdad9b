query_size: 128
key_size: 16
