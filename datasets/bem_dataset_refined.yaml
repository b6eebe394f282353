# The BEM-surrogate dataset re-solved on the refined mesh: the designs, frequencies, water and mass
# rule of bem_dataset.yaml (the same 1,800 designs in the same order), the hull's top panel halved
# four times towards the waterline and an interior lid against the irregular frequencies. On six
# dataset spars against a fine lidded mesh (benchmarks/bem_mesh_rule.py) the worst error of a
# coefficient over its peak falls from 55.7 % (B33 at 2.5 rad/s) to 3.9 %, for 1.7 times the
# solve time. Generate with
#   OMP_NUM_THREADS=1 .venv/bin/mpiexec -n 2 .venv/bin/fowt-mdao bem-dataset datasets/bem_dataset_refined.yaml --out datasets/bem_refined
# (resumable: a rerun solves only the missing shards), and train on it with
#   .venv/bin/fowt-mdao bem-train --data datasets/bem_refined --dataset-config datasets/bem_dataset_refined.yaml --config datasets/bem_training_quick.yaml --workers 2
name: spar BEM dataset, Table 5 lattice, refined lidded mesh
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
waterline_refinement: 4
lid: true
mass:                              # platform mass = rho V - turbine - mooring vertical load / g
  turbine_mass_kg: 599646.0        # tower (geometry, 249,646 kg) + RNA (350,000 kg) of the reference
  mooring_vertical_load_N: 1.685e6 # reference mooring at zero offset (MoorPy)
