# BEM-surrogate training (paper Sec. 4.1.2): hold-out by design (80/10/10), Adam on standardised MSE,
# early stopping; the chosen network is the smallest within 5 % of the best validation MSE.
# Widths are scaled down from the paper's 1,000-16,000 to our dataset size.
depth: [1, 2, 4]
width: [64, 128, 256]
activation: [relu, sigmoid]
learning_rate: [0.001, 0.002, 0.005, 0.01]
max_epochs: 400
batch_size: 256
patience: 30
seed: 1
tolerance: 0.05
