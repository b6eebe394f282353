# The Delta search of Sec. 4.2.2 over all six half-widths {0.1, 0.5, 1, 2, 4, 8} s with the
# architecture the reduced search chose (2 x 128 ReLU, lr 0.002), trained longer (the first model
# stopped at its epoch limit); rows every 2 s of each record. The full grid (mooring_training.yaml,
# 48 trainings) costs about 3.5 h on these 2-core machines.
delta_s: [0.1, 0.5, 1.0, 2.0, 4.0, 8.0]
depth: [2]
width: [128]
activation: [relu]
learning_rate: [0.002]
max_epochs: 300
batch_size: 512
patience: 20
seed: 1
tolerance: 0.05
row_stride: 20
