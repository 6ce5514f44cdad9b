# The write-speed measurement of the README: 3 edges x 4 frames x 5 agents at 512 x 512, over the cpu preset.
edges: {max_count: 3}
camera: {width: 512, height: 512}
sim: {max_frames_per_edge: 4}
