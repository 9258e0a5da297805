# Baselines of the regression gate (ppfc-sim check). Rewritten on purpose by
# scripts/rebaseline.sh on 2026-12-14; tolerances are 5 % of each value with a
# floor per unit, zero for counts. Edit a tolerance by hand when it needs a reason.
scenarios:
  raster:
    file: raster.yaml
    metrics:
      position_rms_mm: {value: 0.20668496804659298, tolerance: 0.01033424840232965}
      tracking_rms_mm: {value: 0.2549837689175329, tolerance: 0.012749188445876644}
      tracking_max_mm: {value: 1.0706980171084468, tolerance: 0.05353490085542234}
      angle_rms_deg: {value: 0.23736209441308856, tolerance: 0.01186810472065443}
      angle_max_deg: {value: 0.7760701644121424, tolerance: 0.03880350822060712}
      layer_height_rms_error_mm: {value: 0.004074550584173357, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.02013742943679487, tolerance: 0.005}
      path_completion: {value: 1, tolerance: 0.001}
      sim_duration_s: {value: 18.729999999999908, tolerance: 0.9364999999999954}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  spiral:
    file: spiral.yaml
    metrics:
      position_rms_mm: {value: 0.3524554338401805, tolerance: 0.017622771692009025}
      tracking_rms_mm: {value: 0.5209160592316003, tolerance: 0.026045802961580017}
      tracking_max_mm: {value: 1.161441043152073, tolerance: 0.05807205215760365}
      angle_rms_deg: {value: 0.3137825812462828, tolerance: 0.01568912906231414}
      angle_max_deg: {value: 0.9850191413160119, tolerance: 0.0492509570658006}
      layer_height_rms_error_mm: {value: 0.004177330064573548, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.02004028388392573, tolerance: 0.005}
      path_completion: {value: 1, tolerance: 0.001}
      sim_duration_s: {value: 15.179999999997026, tolerance: 0.7589999999998513}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  figure_eight:
    file: figure_eight.yaml
    metrics:
      position_rms_mm: {value: 0.2578640637657121, tolerance: 0.012893203188285605}
      tracking_rms_mm: {value: 0.3202375682002482, tolerance: 0.01601187841001241}
      tracking_max_mm: {value: 1.347450527165812, tolerance: 0.0673725263582906}
      angle_rms_deg: {value: 0.21028171450735592, tolerance: 0.010514085725367796}
      angle_max_deg: {value: 0.7521450360963999, tolerance: 0.03760725180482}
      layer_height_rms_error_mm: {value: 0.005695995900630433, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.02011981339026668, tolerance: 0.005}
      path_completion: {value: 1, tolerance: 0.001}
      sim_duration_s: {value: 13.449999999997985, tolerance: 0.6724999999998993}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  noisy_sensor:
    file: noisy_sensor.yaml
    metrics:
      position_rms_mm: {value: 0.20882377965768686, tolerance: 0.010441188982884344}
      tracking_rms_mm: {value: 0.2570388671403662, tolerance: 0.012851943357018312}
      tracking_max_mm: {value: 1.0942091407584544, tolerance: 0.054710457037922725}
      angle_rms_deg: {value: 0.2371701508595024, tolerance: 0.01185850754297512}
      angle_max_deg: {value: 0.775553344814884, tolerance: 0.038777667240744204}
      layer_height_rms_error_mm: {value: 0.005212262532540085, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.01672300267919742, tolerance: 0.005}
      path_completion: {value: 1, tolerance: 0.001}
      sim_duration_s: {value: 18.900000000000116, tolerance: 0.9450000000000058}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
