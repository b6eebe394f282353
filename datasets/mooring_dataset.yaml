# Mooring-surrogate dataset (paper Sec. 4.2.1, Table 12): DOE of mooring/platform design and
# environment; fairlead motion from our C1 model, targets (upwind-line Fx, Fz at the fairlead) from
# MoorDyn driven by that motion. Record: the first 600 s of the 1 h C1 motion (ramped in over 30 s,
# the first 60 s discarded), stored at 10 Hz: 1 h records of MoorDyn would cost 6x the time and
# storage for the same statistics of the wave- and low-frequency tension at this dataset size.
name: mooring dataset, Table 12 DOE
seed: 20261213
n_samples: 2000
shard_size: 10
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
