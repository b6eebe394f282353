# Spar and mooring co-design over the 13 design load cases: minimise the material cost of the hull
# steel, its ballast and the three lines over the draft, the nine radii and the four line variables
# of Sec. 5, with every fatigue, ultimate and serviceability limit met in every case.
# `fowt-mdao optimize cases/codesign.yaml [--model C1|C2] --out DIR`.
kind: codesign
name: spar and mooring co-design (13 design load cases)
design: ../inputs/oc3_9radii.yaml    # nine radii from the keel to the waterline: the BEM surrogate's hull
cases: design_load_cases.yaml
model: C2

hull:
  # RAFT's OC3 spar shell (benchmarks/data/raft_OC3spar.yaml: 0.027 m at 8,500 kg/m^3 with outfitting);
  # 1,800 kg/m^3 keel ballast makes this hull reproduce Table 1's mass and CG (-0.012 %, -0.87 %).
  wall_thickness_m: 0.027
  steel_density_kg_m3: 8500.0
  ballast_density_kg_m3: 1800.0
  gm_min_m: 1.0                      # the system's metacentric height stays above 1 m

cost:
  hull_steel_usd_per_t:
    value: 3120.0
    source: NREL ORBIT SparDesign default stiffened_column_CR (Maness et al. 2017, NREL Offshore BOS model)
  ballast_usd_per_t:
    value: 100.0
    source: NREL ORBIT SparDesign default ballast_material_CR
  chain:                             # 139,745 $ for the reference line: 1.716 $/kg with m2 = 2.0e4 kg/m/m^2
    reference_cost_usd: 139745.0
    reference_diameter_m: 0.07
    reference_length_m: 902.2
  chain_source: the paper's Sec. 5 calibration (Table 14, the reference line's cost)

design_variables:
  hull:
    draft_m: {lower: 75.0, upper: 120.0}       # the BEM surrogate's Table 5 domain
    radius_m: {lower: 3.0, upper: 9.0}
  mooring:                                     # Table 12
    alpha_moor: {lower: 0.0, upper: 1.0}
    chain_diameter_m: {lower: 0.056, upper: 0.084}
    anchor_radius_m: {lower: 676.16, upper: 929.72}
    fairlead_depth_ratio: {lower: 0.4667, upper: 0.7}

constraints:
  fatigue_tower_base:
    # The tower is not a design variable and the illustrative scatter already gives the reference
    # tower base a lifetime damage of 1.13, so the limit is the initial design's: no worse.
    dff: 1.0
    limit: initial
    source: the initial design's damage (the tower is fixed)
  fatigue_fairlead:
    dff: 5.0
    limit: 1.0
    source: DNV-OS-E301 fatigue limit state, gamma_F = 5 where adjacent lines' damages differ (d_F <= 0.8)
  tension_safety_factor: 1.67
  tension_safety_source: API RP 2SK intact dynamic analysis (tension limit 60 % of MBL)
  max_offset_fraction_of_depth: 0.10
  max_nacelle_acc_m_s2: 3.2667       # WEIS analysis-options schema default (constraints.control.nacelle_acceleration)
  max_pitch_deg: 10.0               # the initial design reaches 6.5 deg (F05); WEIS's default 6 deg would start infeasible
  line_length_m: {lower: 721.76, upper: 1082.64}
  # still-water heave and pitch natural periods above the wave band: the largest sea here (U01,
  # Tp 12.5 s) carries almost none of its energy beyond 25 s, the usual spar design rule
  min_natural_period_s: 25.0

restrict_to_surrogate_domain: true

driver:
  optimizer: IPOPT
  backend: auto
  tol: 1.0e-4
  acceptable_tol: 1.0
  acceptable_iter: 5
  acceptable_obj_change_tol: 1.0e-5
  max_iter: 60
  print_level: 0

statics_surge_bound_m: 60.0
