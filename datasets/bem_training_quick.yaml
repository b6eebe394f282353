# The reduced search of the shipped model (each configuration of the full grid in
# bem_training.yaml costs minutes on these 2-core machines): depth {1, 2} x width 128 x sigmoid x
# lr {0.002, 0.005}, each with the learning rate halved on validation plateaus and up to 800
# epochs. Left out on the evidence of the 24-configuration search at 556 designs (the previous
# shipped model's metadata): ReLU (best validation MSE 4.6e-3, against 1.07e-3 for sigmoid),
# width 64 (1.2e-3 at best) and depth 4 (1.2e-3 to 3.6e-3, at up to 8x the training time).
# benchmarks/bem_learning_curve.py found two hidden layers of 128 the best median error from
# about 540 designs. Single trainings of one configuration scatter by up to 2x in their errors, so
# each configuration is trained from three initialisations (init_seeds; the split and scalers come
# from seed) and the selection sees all 12. Training runs in float32. The model file lists the
# trainings it tried.
depth: [1, 2]
width: [128]
activation: [sigmoid]
learning_rate: [0.002, 0.005]
max_epochs: 800
batch_size: 256
patience: 40
lr_patience: 10      # halve the learning rate after 10 epochs without a better validation MSE
min_lr: 1.0e-5
seed: 1
init_seeds: [1, 2, 3]
tolerance: 0.05
n_designs: 1032      # sample ids 0-1031: the shipped model's designs, fixed while the dataset grows
