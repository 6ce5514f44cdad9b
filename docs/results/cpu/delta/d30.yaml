delta: 0.3
