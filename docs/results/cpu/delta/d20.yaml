delta: 0.2
