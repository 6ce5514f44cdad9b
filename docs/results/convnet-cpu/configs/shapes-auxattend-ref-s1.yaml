seed: 1
variant: reference
