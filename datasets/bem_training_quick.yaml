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
# each, init seed 2). Learning the excitation less the hull's Froude-Krylov force
# (excitation_baseline: froude_krylov) improved the worst coefficient scores of the same three-seed
# search (test designs' worst B33 9.3 -> 6.2 %, A33 5.3 -> 4.2 %, complex X3 2.5 -> 0.6 %, median
# 0.53 -> 0.43 %; hold-out worst B33 3.0 -> 1.4 %, though A15 0.27 -> 0.68 %), but that training's
# added mass (which the baseline does not touch) moved the nacelle acceleration's std on
# the unseen hull 0 of benchmarks/bem_coupled_unseen.py by +1.75 % (+2.06 % in all, above the 2 %
# target; hull 2 +1.61 %) against -0.12 % (0.23 %) with this model, so it is not the shipped one.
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
