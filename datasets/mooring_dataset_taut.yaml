# Supplement to mooring_dataset.yaml: the same Table 12 DOE (another seed), simulating only nearly
# taut lines (alpha_moor 0-0.15). The first dataset has 5 of 649 samples below alpha 0.03, and the
# C2 optimisation drove the design exactly there (docs/mooring_optimization.md), where the
# surrogate predicted half MoorDyn's tension std. Everything else as the first dataset.
name: mooring dataset, Table 12 DOE, nearly taut lines
seed: 20261214
n_samples: 4000
shard_size: 20
design: ../inputs/oc3_reference.yaml
chain_diameter_m: {min: 0.056, max: 0.084, count: 5}
fairlead_radius_m: {min: 4.16, max: 6.24, count: 4}
fairlead_z_m: {min: -84.0, max: -56.0, count: 4}
anchor_radius_m: {min: 676.16, max: 929.72, count: 4}
anchor_z_m: {min: -330.0, max: -260.0, count: 4}
line_length_m: {min: 721.76, max: 1082.64, count: 5}
platform_cg_z_m: {min: -98.91, max: -71.93, count: 4}
wind_speed_m_s: {min: 3.0, max: 25.0, count: 4}
turbulence_intensity: {min: 0.12, max: 0.16, count: 3}
hs_m: {min: 0.5, max: 6.0, count: 3}
tp_s: {min: 6.0, max: 10.0, count: 3}
record_s: 600.0
ramp_s: 30.0
discard_s: 60.0
sample_dt_s: 0.1
alpha_moor_range: [0.0, 0.15]
