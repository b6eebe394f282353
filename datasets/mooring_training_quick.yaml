# A reduced search for the first trained model (the full one is mooring_training.yaml):
# Delta {0.5, 2, 8} s x depth {1, 2} x width 128, ReLU, lr 0.002, rows every 2 s of each record.
delta_s: [0.5, 2.0, 8.0]
depth: [1, 2]
width: [128]
activation: [relu]
learning_rate: [0.002]
max_epochs: 100
batch_size: 512
patience: 15
seed: 1
tolerance: 0.05
row_stride: 20
