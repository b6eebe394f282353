# Mooring-cost optimisation of the paper's Sec. 5: minimise the material cost of one mooring line
# over alpha_moor, chain diameter, anchor radius and fairlead depth ratio, with the rated case's
# maximum offset (mean + std surge) and most-loaded-line tension std no larger than the initial design's.
# `fowt-mdao optimize cases/mooring_optimization.yaml [--model C1|C2] --out DIR`.
name: mooring-line cost minimisation (Sec. 5)
design: ../inputs/oc3_9radii.yaml   # nine radii, so both models apply (C2's BEM surrogate needs them)
cases: verification.yaml
case: "3.2"                          # rated wind and waves
model: C2

cost:
  # The chain cost rate [$/kg] is calibrated so that the paper's reference line (d = 0.07 m,
  # 902.2 m) costs $139,745: rate = 139745 / (m2 d^2 L) = 1.716 $/kg with m2 = 2.0e4 kg/m/m^2.
  reference_cost_usd: 139745.0
  reference_diameter_m: 0.07
  reference_length_m: 902.2

design_variables:                    # bounds from Table 12
  alpha_moor: {lower: 0.0, upper: 1.0}         # L = chord + alpha (span + height - chord)
  chain_diameter_m: {lower: 0.056, upper: 0.084}
  anchor_radius_m: {lower: 676.16, upper: 929.72}
  fairlead_depth_ratio: {lower: 0.4667, upper: 0.7}  # -z_F / T: z_F from -56 to -84 m at T = 120 m

constraints:
  # max_offset_m and tension_std_kN unset: the initial design's values at the rated case.
  # The line length stays within Table 12's range, the mooring surrogate's training domain.
  line_length_m: {lower: 721.76, upper: 1082.64}

# alpha_moor and the line length are narrowed to the mooring surrogate's trained domain (line
# shapes of the central 98 % of its samples: alpha 0.0066-0.958 for the shipped model), for C1 and
# C2 alike. Without it, C2 with the earlier, direct network drove the line taut (alpha 0.010,
# where 5 of 649 training samples lay) and predicted half the tension std that MoorDyn then gave
# (60.6 against 122.8 kN).
restrict_to_surrogate_domain: true

driver:
  optimizer: IPOPT
  backend: auto                      # pyOptSparse when importable, else cyipopt
  tol: 1.0e-4
  # The gradients are OpenMDAO's totals from the declared partials (finite differences only for a
  # mooring-loads method without them, with fd_step and fd_form below). IPOPT also stops ("solved
  # to an acceptable level") after 5 iterations whose cost changes by less than 1e-5 relative,
  # with the constraints met to acceptable_constr_viol_tol (IPOPT's default, 1e-2 of the scaled
  # ratios).
  acceptable_tol: 1.0
  acceptable_iter: 5
  acceptable_obj_change_tol: 1.0e-5
  max_iter: 100
  print_level: 0
  fd_step: 0.01                      # relative forward step (above the Broyden statics' noise), if used
  fd_form: forward

statics_surge_bound_m: 60.0
