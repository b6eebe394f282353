# The reduced search of the shipped model (each configuration of the full grid in
# bem_training.yaml costs minutes on these 2-core machines): two hidden layers of width 128,
# sigmoid, lr 0.005, with the learning rate halved on validation plateaus and up to 1,200 epochs.
# Left out on evidence: ReLU, width 64 and depth 4 (the 24-configuration search at 556 designs: best
# validation MSE 4.6e-3, 1.2e-3 and 1.2e-3 against 1.07e-3 for 2 x 128 sigmoid), one hidden layer
# and lr 0.002 (the 12-training search at 1,032 designs: 7.0e-4 to 9.8e-4 and 3.9e-4 to 5.4e-4
# against 3.1e-4 to 4.3e-4 for 2 x 128 at lr 0.005), width 256 (the 6-training search at 1,200
# designs: 2.9e-4 to 5.8e-4, still improving at epoch 1,200, against 2.2e-4 to 2.6e-4 for 2 x 128).
# Single trainings of one configuration scatter by up to 2x in their errors, so the configuration is
# trained from three initialisations (init_seeds; the split and scalers come from seed) and the
# selection sees all three. The targets are standardised per coefficient and frequency
# (target_scaling: frequency), which brought the test designs' worst B33 from 16.6 % to 9.3 % and
# A33 from 7.5 % to 5.3 % against standardising per coefficient over all frequencies (one training
# each, init seed 2). The network learns the excitation less the Froude-Krylov force of the hull
# (excitation_baseline: froude_krylov, exact and cheap for an axisymmetric spar), which brought the
# test designs' worst B33 from 9.3 % to 6.2 %, A33 from 5.3 % to 4.2 % and the worst complex heave
# excitation from 2.5 % to 0.6 % against learning the whole excitation (the same three
# initialisations each; the hold-out spars' worst B33 from 3.0 % to 1.4 %).
# Training runs in float32. The model file lists the trainings it tried.
depth: [2]
width: [128]
activation: [sigmoid]
learning_rate: [0.005]
max_epochs: 1200
batch_size: 256
patience: 40
lr_patience: 10      # halve the learning rate after 10 epochs without a better validation MSE
min_lr: 1.0e-5
seed: 1
init_seeds: [1, 2, 3]
tolerance: 0.05
n_designs: 1200      # sample ids 0-1199: the shipped model's designs, fixed while the dataset grows
target_scaling: frequency
excitation_baseline: froude_krylov
