seed: 1337
