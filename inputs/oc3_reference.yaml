# The paper's reference FOWT: OC3-Hywind spar + NREL 5 MW, with the paper's modified mooring.
# Sources: paper Tables 1, 2 and 11, Eqs (25)-(26); tower and hull geometry from
# benchmarks/data/raft_OC3spar.yaml (WISDEM/RAFT designs/OC3spar.yaml, Apache-2.0; see NOTICE).
# Units are in the key names (SI). Coordinates: origin at the still waterline on the spar axis, z up.
name: OC3-Hywind spar, NREL 5 MW, paper reference mooring

environment:
  water_depth_m: 320.0
  rho_water_kg_m3: 1025.0
  gravity_m_s2: 9.80665

platform:
  hull:
    # 9.4 m diameter below -12 m, linear taper to 6.5 m at -4 m, 6.5 m to the waterline (and above,
    # up to the 10 m freeboard where the tower starts). Table 1 prints "6.5-9.7"; OC3 gives 9.4.
    draft_m: 120.0
    stations_z_m: [-120.0, -12.0, -4.0, 0.0]
    radii_m: [4.7, 4.7, 3.25, 3.25]
    freeboard_m: 10.0
  mass_kg: 7.47e6                    # Table 1, including ballast
  cg_z_m: -89.92                     # Table 1
  pitch_inertia_cg_kg_m2: 4.23e9     # Table 1, about the platform CG
  drag_coefficient: 0.6              # Sec. 3.2 (Borgman linearisation)
  additional_damping:                # OC3 additional linear damping (Jonkman 2010)
    surge_N_s_m: 1.0e5
    heave_N_s_m: 1.3e5
    pitch_N_m_s_rad: 0.0

turbine:
  hub_height_m: 90.0                 # Table 2
  rotor_file: nrel5mw_rotor.yaml     # NREL 5 MW blade, polars, schedule limits (CCBlade)
  aero_table: aero_nrel5mw           # fowt_mdao/data/aero_nrel5mw.npz from `fowt-mdao aero-precompute`
  rna:
    # NREL 5 MW definition (Jonkman et al. 2009, Tables 1-1 and 3-1): the rotor (3 blades of 17,740 kg
    # and the 56,780 kg hub) at the hub centre, 5.0191 m upwind of the tower axis at 90 m, and the
    # 240,000 kg nacelle at its CG 1.9 m downwind of the tower axis and 1.75 m above the 87.6 m tower
    # top. Together 350,000 kg (Table 2) with the CG 0.27 m upwind of the tower axis at 89.55 m.
    parts:
      - {name: rotor, mass_kg: 110000.0, x_m: -5.0191, z_m: 90.0}
      - {name: nacelle, mass_kg: 240000.0, x_m: 1.9, z_m: 89.35}
    pitch_inertia_cg_kg_m2: 26159984.0   # RAFT OC3 IrRNA
  tower:                             # RAFT OC3 tower; 8500 kg/m^3 includes paint, bolts, flanges
    stations_z_m: [10.0, 17.76, 25.52, 33.28, 41.04, 48.8, 56.56, 64.32, 72.08, 79.84, 87.6]
    outer_diameter_m: [6.5, 6.237, 5.974, 5.711, 5.448, 5.185, 4.922, 4.659, 4.396, 4.133, 3.87]
    wall_thickness_m: [0.027, 0.0262, 0.0254, 0.0246, 0.0238, 0.023, 0.0222, 0.0214, 0.0206, 0.0198, 0.019]
    material_density_kg_m3: 8500.0

mooring:                             # Table 1
  # OC3 Hywind's own anchor headings (Jonkman 2010): wind and waves travel towards +x, so lines 2 and
  # 3 pull upwind at +-60 deg to the wind and share the largest mean tension. Every line load of a case
  # (summary tension, fatigue, limits, MoorDyn replay, the mooring surrogate) is taken on the most
  # loaded line at the case's mean offsets, in that line's own vertical plane; of lines within 0.1 %
  # of the largest tension, the one anchored farthest upwind (line 2 in every verification case).
  # An in-plane layout with a line directly upwind, e.g. [180, 300, 60], is also supported.
  line_headings_deg: [0.0, 120.0, 240.0]
  fairlead_radius_m: 5.2
  fairlead_z_m: -70.0
  anchor_radius_m: 845.2
  anchor_z_m: -320.0
  unstretched_length_m: 902.2
  chain:                             # Table 11, studless R3 chain
    grade: R3
    nominal_diameter_m: 0.07
    mass_per_d2_kg_m3: 2.0e4         # m = m2 d^2 (Eq. 25)
    ea_per_d2_N_m2: 85.6e9           # EA = EA2 d^2 + EA3 d^3 (Eq. 26)
    ea_per_d3_N_m3: -3.93e7
    # Volume-equivalent (buoyancy and drag) diameter / nominal diameter. Table 11 gives none. 1.0 is
    # the paper's verified system: at the paper's reported mean offsets it makes the mooring's
    # horizontal force match the reported mean thrust and the line tension match the reported tension
    # within ~1 % in the three wind-and-wave cases, where MoorPy's studless-chain convention 1.8 falls
    # ~8 % and ~9 % short. Its cost: the still-water pretension is 938 kN at equilibrium (1.8 gives
    # 857 kN; Table 1: 859 kN) and the heavier wet chain deepens the mean heave (still water -0.81 m
    # against -0.33 m, rated -1.40 m against -0.84 m).
    # Set 1.8 for MoorPy's convention.
    volumetric_diameter_ratio: 1.0
    normal_drag_coefficient: 1.333
    axial_drag_coefficient: 0.639
    normal_added_mass_coefficient: 1.0
    axial_added_mass_coefficient: 0.5

hydro:
  # solver unset: the model decides (C1 Capytaine, C2 the BEM surrogate). This hull is not a nine-radius
  # spar, so under C2 the surrogate warns and falls back to Capytaine.
  fallback: capytaine
  # BEM frequencies [rad/s]: 0.05-0.3 step 0.05, 0.3-1.5 step 0.05, 1.5-2.5 step 0.1 (40 values).
  omega_rad_s: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75,
                0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4, 1.45, 1.5,
                1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5]
  max_panel_size_m: 2.5              # the mesh also honours lambda_min / 4 at the highest frequency
  n_azimuth: 64                      # sectors around the axis (A_inf converges slowly in this count)
