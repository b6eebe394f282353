# The dataset of bem_dataset.yaml (the same draw, mesh and frequencies, sample for sample) solved with
# an axisymmetric lid just below the waterline (lid: true; adapters/capytaine_bem.lid_mesh), which
# removes the interior problem's irregular frequencies (from about 1.6 rad/s for a 9 m waterline
# radius). There, without a lid, Capytaine's heave damping and the Haskind damping of its own
# excitation differ by up to 7.1 % (NRMSE) on the shipped model's test designs and B33 can be
# negative; with the top frequencies re-solved with the lid they agree to 3.4 % at worst
# (benchmarks/bem_irregular_frequencies.py). The lid keeps the rotation symmetry of the solve.
# Generated into datasets/bem_lid with the same resumable shards:
#   mpiexec -n 2 fowt-mdao bem-dataset datasets/bem_dataset_lid.yaml --out datasets/bem_lid
name: spar BEM dataset, Table 5 lattice, lidded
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
lid: true
mass:                              # platform mass = rho V - turbine - mooring vertical load / g
  turbine_mass_kg: 599646.0        # tower (geometry, 249,646 kg) + RNA (350,000 kg) of the reference
  mooring_vertical_load_N: 1.685e6 # reference mooring at zero offset (MoorPy)
