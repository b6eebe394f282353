# Residual mooring surrogate (the shipped model): the network learns MoorDyn's fairlead loads minus
# quasi-static MoorPy's on the same fairlead motion, i.e. only the line's dynamics; predictions add
# the quasi-static loads back (fowt_mdao/surrogates/mooring_baseline.py). On the three datasets:
# `fowt-mdao mooring-train --data datasets/mooring --data datasets/mooring_taut
#  --data datasets/mooring_swell --config THIS --workers 2` (the default --data).
# Each window enters as its centre value and the other samples' offsets from it (window_form:
# relative); with absolute windows the same search reached validation MSE 0.22 instead of 0.034
# (Delta 0.5-2 s). Delta over all six values of Sec. 4.2.2 x width {64, 128}, 2 layers, ReLU,
# learning rate halved on plateaus.
target: residual
window_form: relative
delta_s: [0.1, 0.5, 1.0, 2.0, 4.0, 8.0]
depth: [2]
width: [64, 128]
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
