seed: 2
variant: reference
