# The BEM-surrogate dataset re-solved on a refined mesh: the designs, frequencies, water and mass
# rule of bem_dataset.yaml (the same 1,800 designs in the same order), the hull's top panel halved
# three times towards the waterline, an interior lid against the irregular frequencies, and at
# least eight panels per wavelength at every frequency (2.0 and 2.5 rad/s, whose 15.4 m and 9.9 m
# waves the 2.46 m panels resolve only 6 and 4 times, are solved on 1.93 m and 1.23 m meshes of
# their own). On four 9 m-waterline test designs (benchmarks/bem_top_frequency.py) the gap between
# B33 and the Haskind damping of the mesh's own excitation at 2.5 rad/s is at most 1.7 % of B33's
# peak with this rule, against 60 % with four panels per wavelength and four halvings, and 4.1 %
# with three. Generate with
#   OMP_NUM_THREADS=1 .venv/bin/mpiexec -n 2 .venv/bin/fowt-mdao bem-dataset datasets/bem_dataset_refined.yaml --out datasets/bem_refined
# (resumable: a rerun solves only the missing shards), and train on it with
#   .venv/bin/fowt-mdao bem-train --data datasets/bem_refined --dataset-config datasets/bem_dataset_refined.yaml --config datasets/bem_training_quick.yaml --workers 2
name: spar BEM dataset, Table 5 lattice, refined lidded mesh, 8 panels per wavelength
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
waterline_refinement: 3
lid: true
min_panels_per_wavelength: 8
mass:                              # platform mass = rho V - turbine - mooring vertical load / g
  turbine_mass_kg: 599646.0        # tower (geometry, 249,646 kg) + RNA (350,000 kg) of the reference
  mooring_vertical_load_N: 1.685e6 # reference mooring at zero offset (MoorPy)
