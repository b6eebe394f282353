# Design load cases: 12 fatigue conditions and 1 ultimate condition (paper Sec. 4.2.3, Table 16).
# ILLUSTRATIVE SCATTER: the paper's NE8 site data is not public. Wind-speed bin probabilities follow a
# Weibull distribution (A = 10.5 m/s, k = 2.1) over bins spanning cut-in (3 m/s) to cut-out (25 m/s),
# normalised to sum to 1; Hs and Tp grow with the wind speed through the paper's Table 3 operating
# points (8.5 m/s: 1.44 m / 8.14 s, 11.4 m/s: 1.87 m / 7.48 s, 15.1 m/s: 2.68 m / 7.63 s); TI falls
# from 16 % to 12 % with wind speed within the aero table's range. The wave rose is illustrative too.
name: illustrative design load cases
analysis:
  duration_s: 3600.0
  time_step_s: 0.05
  seed: 1
  # omega_min_rad_s unset: the response band starts at the record's fundamental 2 pi / duration_s
  omega_max_rad_s: 2.5
  viscous_rtol: 1.0e-4
fatigue:
  design_life_years: 25.0
  hours_per_year: 8766.0
  half_cycles: half                 # ASTM E1049: residual half cycles count 0.5 (or: full, discard)
  sn_curves:                        # paper Table 4; stress range in MPa, log N = log a - m log S
    dnv_c1_air: {m: 3.0, a: 2.8119e12}          # DNVGL-RP-C203, welded joint in air
    dnv_studless_chain: {m: 3.0, a: 6.0e10}     # DNV-OS-E301, studless chain
  tower_base_curve: dnv_c1_air
  fairlead_curve: dnv_studless_chain
  tower_base_scf: 1.22              # hotspot stress concentration factor (Eq. 24)
  chain_corrosion_mm_per_year: 0.1  # Eq. (19), over the design life
  del_reference_cycles_per_hour: 3600.0   # DELs per 1 h condition at 1 Hz equivalent cycles
wave_rose:                          # mean wave direction relative to the analysed heading, probability
  directions_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  probabilities: [0.25, 0.15, 0.05, 0.05, 0.15, 0.15, 0.10, 0.10]
cases:
  "F01": {kind: fatigue, probability: 0.1296, wind_speed_m_s: 4, turbulence_intensity: 0.16, hs_m: 1.0, tp_s: 8.5}
  "F02": {kind: fatigue, probability: 0.1923, wind_speed_m_s: 6, turbulence_intensity: 0.16, hs_m: 1.15, tp_s: 8.3}
  "F03": {kind: fatigue, probability: 0.1798, wind_speed_m_s: 8.5, turbulence_intensity: 0.14, hs_m: 1.44, tp_s: 8.14}
  "F04": {kind: fatigue, probability: 0.1200, wind_speed_m_s: 10, turbulence_intensity: 0.14, hs_m: 1.62, tp_s: 7.8}
  "F05": {kind: fatigue, probability: 0.1070, wind_speed_m_s: 11.4, turbulence_intensity: 0.14, hs_m: 1.87, tp_s: 7.48}
  "F06": {kind: fatigue, probability: 0.1031, wind_speed_m_s: 13, turbulence_intensity: 0.14, hs_m: 2.2, tp_s: 7.5}
  "F07": {kind: fatigue, probability: 0.0764, wind_speed_m_s: 15.1, turbulence_intensity: 0.14, hs_m: 2.68, tp_s: 7.63}
  "F08": {kind: fatigue, probability: 0.0456, wind_speed_m_s: 17, turbulence_intensity: 0.12, hs_m: 3.1, tp_s: 8.0}
  "F09": {kind: fatigue, probability: 0.0260, wind_speed_m_s: 19, turbulence_intensity: 0.12, hs_m: 3.6, tp_s: 8.5}
  "F10": {kind: fatigue, probability: 0.0129, wind_speed_m_s: 21, turbulence_intensity: 0.12, hs_m: 4.1, tp_s: 9.0}
  "F11": {kind: fatigue, probability: 0.0058, wind_speed_m_s: 23, turbulence_intensity: 0.12, hs_m: 4.6, tp_s: 9.5}
  "F12": {kind: fatigue, probability: 0.0015, wind_speed_m_s: 25, turbulence_intensity: 0.12, hs_m: 5.2, tp_s: 10.0}
  "U01": {kind: ultimate, description: "severe operating sea at cut-out", wind_speed_m_s: 25, turbulence_intensity: 0.12, hs_m: 8.0, tp_s: 12.5}
