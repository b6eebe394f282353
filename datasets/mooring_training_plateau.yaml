# Retraining with the learning rate halved on validation plateaus and up to 500 epochs (the shipped
# model, trained with a constant rate, stopped at its 100-epoch limit), on the first dataset plus
# the nearly-taut supplement:
# `fowt-mdao mooring-train --data datasets/mooring --data datasets/mooring_taut --config THIS --workers 2`.
# Delta {0.5, 1} s (the two best of the six-value search) x width {128, 256}, 2 layers, ReLU.
delta_s: [0.5, 1.0]
depth: [2]
width: [128, 256]
activation: [relu]
learning_rate: [0.002]
max_epochs: 500
batch_size: 512
patience: 30
lr_patience: 8
min_lr: 1.0e-5
seed: 1
tolerance: 0.05
row_stride: 20
