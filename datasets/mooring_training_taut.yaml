# Training on the first dataset plus the nearly-taut supplement (mooring_dataset_taut.yaml):
# `fowt-mdao mooring-train --data datasets/mooring --data datasets/mooring_taut --config THIS`.
# Delta {0.5, 1} s (the two best of the six-value search) x width {128, 256}, 2 layers, ReLU.
delta_s: [0.5, 1.0]
depth: [2]
width: [128, 256]
activation: [relu]
learning_rate: [0.002]
max_epochs: 300
batch_size: 512
patience: 20
seed: 1
tolerance: 0.05
row_stride: 20
