input_width: 64
input_height: 64
