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
# shipped network is their mean (ensemble: init_seeds). The targets are standardised per
# coefficient and frequency (target_scaling: frequency), which brought the test designs' worst B33
# from 16.6 % to 9.3 % and A33 from 7.5 % to 5.3 % against standardising per coefficient over all
# frequencies (one training each on 1,200 designs, init seed 2). Learning the excitation less the
# hull's Froude-Krylov force (excitation_baseline: froude_krylov; on 1,200 designs) improved the
# worst coefficient scores of a single selected training (test designs' worst B33 9.3 -> 6.2 %, A33
# 5.3 -> 4.2 %, complex X3 2.5 -> 0.6 %, median 0.53 -> 0.43 %), but its added mass (which the
# baseline does not touch) moved the nacelle acceleration's std on the unseen hull 0 of
# benchmarks/bem_coupled_unseen.py by +2.06 % in all, above the 2 % target, and the mean of its
# three trainings by 1.22 % (hull 2 0.89 %), against 0.30 % (0.11 %) for the shipped model, so it
# is left out. All 1,800 designs against the first 1,200 (the mean of three each): test median
# 0.34 against 0.42 %, worst A33 3.5 against 5.5 %, B33 6.6 % in both; a 2,400-epoch cap gave
# validation MSE 2.3e-4 and 1.8e-4 against 2.5e-4 and 1.9e-4 but the same worst B33.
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
n_designs: 1800      # sample ids 0-1799: the whole dataset
target_scaling: frequency
ensemble: init_seeds   # the shipped network averages the three initialisations
