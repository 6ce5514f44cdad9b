sun: {direction: [0, 0, 1]}
[a, b]: 1
