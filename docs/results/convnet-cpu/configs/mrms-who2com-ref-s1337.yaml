seed: 1337
variant: reference
