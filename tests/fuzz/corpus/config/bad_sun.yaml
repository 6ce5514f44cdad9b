sun:
  direction: [0, 0, 0]
sky:
  zenith: [2, 0, 0]
