# The reduced search of the shipped model (each configuration of the full grid in
# bem_training.yaml costs minutes on these 2-core machines): depth {1, 2, 4} x width {64, 128} x
# {ReLU, sigmoid} x lr {0.002, 0.005}, each with the learning rate halved on validation plateaus
# and up to 800 epochs. Width 256 (4x the cost) never came within 5 % of the best in the
# previous 24-configuration search at 408 designs. Trial at 536 designs, 2 x 64 sigmoid, lr 0.005:
# validation MSE 6.2e-4 (best epoch 464) against 2.1e-3 with a constant rate, 300 epochs and 408
# designs. Training runs in float32. The shipped model's metadata lists the configurations it tried.
depth: [1, 2, 4]
width: [64, 128]
activation: [relu, sigmoid]
learning_rate: [0.002, 0.005]
max_epochs: 800
batch_size: 256
patience: 40
lr_patience: 10      # halve the learning rate after 10 epochs without a better validation MSE
min_lr: 1.0e-5
seed: 1
tolerance: 0.05
n_designs: 1032      # sample ids 0-1031: the shipped model's designs, fixed while the dataset grows
