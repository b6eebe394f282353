# Mooring-surrogate training (paper Sec. 4.2.2): inputs at time t are d, l, z, R and x_F, z_F over
# [t - Delta, t + Delta]; outputs F_x(t), F_z(t) [kN]. Split 80/10/10 by sample, the 5 % smallest-
# network rule within each Delta and then across Delta. Rows: every row_stride-th time step.
delta_s: [0.1, 0.5, 1.0, 2.0, 4.0, 8.0]
depth: [1, 2]
width: [64, 128]
activation: [relu]
learning_rate: [0.002, 0.005]
max_epochs: 200
batch_size: 512
patience: 20
seed: 1
tolerance: 0.05
row_stride: 10
