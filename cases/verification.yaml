# The 12 dynamic-model verification cases of the paper's Table 3 (NE8 site conditional statistics).
# Wind cases use TI = 14 % (the paper's Fig. 9); the paper does not list TI per case.
name: Table 3 verification cases
analysis:
  duration_s: 3600.0        # 1 h records
  time_step_s: 0.05
  seed: 1                   # random wave phases; a case may override
  # response band solved in the frequency domain: from the record's fundamental (omega_min_rad_s unset,
  # 2 pi / duration_s) so that the turbulent thrust keeps its lowest-frequency energy, up to:
  omega_max_rad_s: 2.5
  viscous_rtol: 1.0e-4      # Borgman drag linearisation tolerance (relative change of B_v)
cases:
  "1.1": {description: wave only, hs_m: 1.0, tp_s: 8.0}
  "1.2": {description: wave only, hs_m: 2.0, tp_s: 8.0}
  "1.3": {description: wave only, hs_m: 1.0, tp_s: 16.0}
  "1.4": {description: wave only, hs_m: 2.0, tp_s: 16.0}
  "1.5": {description: wave only, hs_m: 1.0, tp_s: 32.0}
  "2.1": {description: "wind only, below rated", wind_speed_m_s: 4.0, turbulence_intensity: 0.14}
  "2.2": {description: "wind only, below rated", wind_speed_m_s: 8.5, turbulence_intensity: 0.14}
  "2.3": {description: "wind only, rated", wind_speed_m_s: 11.4, turbulence_intensity: 0.14}
  "2.4": {description: "wind only, above rated", wind_speed_m_s: 15.1, turbulence_intensity: 0.14}
  "3.1": {description: "wind and waves, below rated", hs_m: 1.44, tp_s: 8.14, wind_speed_m_s: 8.5, turbulence_intensity: 0.14}
  "3.2": {description: "wind and waves, rated", hs_m: 1.87, tp_s: 7.48, wind_speed_m_s: 11.4, turbulence_intensity: 0.14}
  "3.3": {description: "wind and waves, above rated", hs_m: 2.68, tp_s: 7.63, wind_speed_m_s: 15.1, turbulence_intensity: 0.14}
