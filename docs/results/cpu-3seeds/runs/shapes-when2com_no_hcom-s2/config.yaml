# mapsim bench --data /work/H/data/shapes --split shapes --methods when2com_no_hcom --preset cpu --config /work/H/configs/shapes-when2com_no_hcom-s2.yaml
input_width: 64
input_height: 64
backbone: convnet
width: 0.125
output_stride: 4
key_query_stride: 0
key_query_width: 0
batch: 2
iterations: 3000
learning_rate: 0.001
lr_schedule: cosine
seed: 2
eval_every: 250
checkpoint_every: 250
val_frames: 0
test_frames: 0
eval_batch: 16
query_size: 32
key_size: 256
delta: 0
self_warmup: 0
own_dropout: 0.5
variant: paper
test_split: test
cases:
  mrms:
    own_dropout: 0.25
  shapes:
    input_size: 48
    batch: 8
    iterations: 3000
    output_stride: 16
    own_dropout: 0.25
    key_query_width: 0.0625
  srms:
    query_size: 8
    self_warmup: 0.25
