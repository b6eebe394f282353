# BEM-surrogate dataset (paper Sec. 4.1.1, Table 5): spar designs of draft 75-120 m (step 5) and nine
# radii 3-9 m (step 1) equally spaced from the keel to the waterline, drawn without replacement from
# the full factorial lattice (10 x 7^9 = 403,536,070 designs) with a fixed seed, in blocks of 600: the
# first 600 designs are the original dataset's, and each further block of 600 comes from its own seed
# stream (seed, j), so extending n_designs leaves every design drawn before where it was.
# Frequencies: 0.05-0.15 step 0.05 (3), 0.18-1.24 step 0.01 (107), 1.5-2.5 step 0.5 (3) = 113 values,
# our reading of the paper's grid. Mesh and water depth as the reference design's CapytaineBEM, so the
# surrogate emulates exactly the solver it replaces.
name: spar BEM dataset, Table 5 lattice
seed: 20261213
n_designs: 1800
draw_block: 600
shard_size: 4
draft_m: {min: 75.0, max: 120.0, step: 5.0}
radius_m: {min: 3.0, max: 9.0, step: 1.0}
n_radii: 9
omega_segments_rad_s: [[0.05, 0.15, 0.05], [0.18, 1.24, 0.01], [1.5, 2.5, 0.5]]
water_depth_m: 320.0
rho_water_kg_m3: 1025.0
gravity_m_s2: 9.80665
max_panel_size_m: 2.5
n_azimuth: 64
mass:                              # platform mass = rho V - turbine - mooring vertical load / g
  turbine_mass_kg: 599646.0        # tower (geometry, 249,646 kg) + RNA (350,000 kg) of the reference
  mooring_vertical_load_N: 1.685e6 # reference mooring at zero offset (MoorPy)
