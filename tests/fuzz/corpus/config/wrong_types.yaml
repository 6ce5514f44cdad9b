generate: 3
unknown: 1
