# Every key of `mapsim bench --config FILE`, with the cpu preset's values. A key given here overrides
# the preset (--preset smoke|cpu|paper); an unknown key is an error.
backbone: convnet        # the trunk: resnet18 (the paper's) or convnet (six conv-BN-ReLU layers with the squeezer)
input_width: 64          # network input, pixels; the dataset is resized at load (area for RGB, nearest for labels)
input_height: 64
width: 0.125             # channel multiplier of every layer (1 = the paper's ResNet18, 512 channels out)
output_stride: 4         # the encoder's: resnet18 32 (the paper's), 16 or 8 (last stages dilated); convnet 4 to 32
key_query_stride: 0      # When2com's key/query trunk's, as output_stride; 0 = output_stride
key_query_width: 0        # When2com's key/query trunk's channel multiplier; 0 = width
batch: 2                 # frames per step, each with all N agents
iterations: 3000         # training steps per method
learning_rate: 0.001     # Adam
lr_schedule: cosine      # constant, or cosine from learning_rate down to 0 at the last step
seed: 1337
eval_every: 250          # steps between validations; the best checkpoint by validation is tested
checkpoint_every: 250    # steps between resumable checkpoints (last.pt)
val_frames: 0            # validation frames used (0 = the whole split)
test_frames: 0           # test frames used (0 = the whole split)
eval_batch: 16           # frames per evaluation batch
query_size: 32           # When2com's Q
key_size: 256            # When2com's K (the paper's is 1024)
delta: 0                 # activation threshold; 0 = the variant's: 1/N (the paper), 0.2 (the released code)
self_warmup: 0           # fraction of the steps in which an agent is no candidate of its own row of M (0 = the paper's)
own_dropout: 0.5         # per agent and training step, the chance that the decoder's copy of its own features is zeroed (0 = the paper's)
variant: paper           # paper: the paper's formulas; reference: the released code's, for the methods it has
test_split: test         # the split the figures are of; val or train for a dataset without test frames (--test-split)
# A case's own settings in place of the ones above, by case (srms, mrms, mrmps, shapes); a key left out
# is the run's. Keys: input_size (a square input), batch, iterations, output_stride, query_size,
# self_warmup, own_dropout, key_query_width.
cases:
  shapes:
    batch: 8             # 72 views a step: at 18 the held-out validation still rose
    input_size: 48       # the 64 x 64 views area-averaged: the accuracy held in 0.57 of the time
    iterations: 3000
    key_query_width: 0.0625  # 16 channels: this trunk runs at the encoder's stride, so costs as much
    own_dropout: 0.25    # When2com's validation higher in 2 of 3 seeds than at 0.5
    output_stride: 16    # a 3 x 3 grid: at 16 x 16 (64 x 64, stride 4) the degraded views lost their object
  mrms:
    own_dropout: 0.25    # validation higher in 2 of 3 seeds than at 0.5, fewer links from normal agents
  srms:
    query_size: 8        # the paper's Q in SRMS (every preset's)
    self_warmup: 0.25    # its one scored agent's row took itself without it
