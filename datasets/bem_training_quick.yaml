# A reduced search used while the dataset is still growing (each configuration of the full grid in
# bem_training.yaml costs minutes on these 2-core machines): depth {1, 2, 4} x width {64, 256} x
# {ReLU, sigmoid} x lr {0.002, 0.005}. The shipped model's metadata lists the configurations it tried.
depth: [1, 2, 4]
width: [64, 256]
activation: [relu, sigmoid]
learning_rate: [0.002, 0.005]
max_epochs: 300
batch_size: 256
patience: 25
seed: 1
tolerance: 0.05
