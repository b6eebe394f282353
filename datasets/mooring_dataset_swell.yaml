# Supplement to mooring_dataset.yaml: the same mooring and platform DOE (another seed) in longer and
# higher seas than Table 12's (Tp 6-10 s, Hs 0.5-6 m, wind 3-25 m/s): swell up to the verification
# case 1.5 (Tp 32 s, near the spar's heave resonance), the severe sea of U01 (Hs 8 m, Tp 12.5 s)
# and wave-only seas (wind 0). Everything else as the first dataset.
name: mooring dataset, swell and severe seas
seed: 20261215
n_samples: 1200
shard_size: 10
design: ../inputs/oc3_reference.yaml
chain_diameter_m: {min: 0.056, max: 0.084, count: 5}
fairlead_radius_m: {min: 4.16, max: 6.24, count: 4}
fairlead_z_m: {min: -84.0, max: -56.0, count: 4}
anchor_radius_m: {min: 676.16, max: 929.72, count: 4}
anchor_z_m: {min: -330.0, max: -260.0, count: 4}
line_length_m: {min: 721.76, max: 1082.64, count: 5}
platform_cg_z_m: {min: -98.91, max: -71.93, count: 4}
wind_speed_m_s: {min: 0.0, max: 25.0, count: 6}
turbulence_intensity: {min: 0.12, max: 0.16, count: 3}
hs_m: {min: 0.5, max: 8.0, count: 4}
tp_s: {min: 12.0, max: 32.0, count: 6}
record_s: 600.0
ramp_s: 30.0
discard_s: 60.0
sample_dt_s: 0.1
