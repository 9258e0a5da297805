scenarios:
  raster:
    file: raster.yaml
    metrics:
      position_rms_mm: {value: 0, tolerance: 0}
      tracking_rms_mm: {value: 0, tolerance: 0}
      tracking_max_mm: {value: 0, tolerance: 0}
      angle_rms_deg: {value: 0, tolerance: 0}
      angle_max_deg: {value: 0, tolerance: 0}
      layer_height_rms_error_mm: {value: 0, tolerance: 0}
      layer_height_max_error_mm: {value: 0, tolerance: 0}
      path_completion: {value: 0, tolerance: 0}
      sim_duration_s: {value: 0, tolerance: 0}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  spiral:
    file: spiral.yaml
    metrics:
      position_rms_mm: {value: 0, tolerance: 0}
      tracking_rms_mm: {value: 0, tolerance: 0}
      tracking_max_mm: {value: 0, tolerance: 0}
      angle_rms_deg: {value: 0, tolerance: 0}
      angle_max_deg: {value: 0, tolerance: 0}
      layer_height_rms_error_mm: {value: 0, tolerance: 0}
      layer_height_max_error_mm: {value: 0, tolerance: 0}
      path_completion: {value: 0, tolerance: 0}
      sim_duration_s: {value: 0, tolerance: 0}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  figure_eight:
    file: figure_eight.yaml
    metrics:
      position_rms_mm: {value: 0, tolerance: 0}
      tracking_rms_mm: {value: 0, tolerance: 0}
      tracking_max_mm: {value: 0, tolerance: 0}
      angle_rms_deg: {value: 0, tolerance: 0}
      angle_max_deg: {value: 0, tolerance: 0}
      layer_height_rms_error_mm: {value: 0, tolerance: 0}
      layer_height_max_error_mm: {value: 0, tolerance: 0}
      path_completion: {value: 0, tolerance: 0}
      sim_duration_s: {value: 0, tolerance: 0}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  noisy_sensor:
    file: noisy_sensor.yaml
    metrics:
      position_rms_mm: {value: 0, tolerance: 0}
      tracking_rms_mm: {value: 0, tolerance: 0}
      tracking_max_mm: {value: 0, tolerance: 0}
      angle_rms_deg: {value: 0, tolerance: 0}
      angle_max_deg: {value: 0, tolerance: 0}
      layer_height_rms_error_mm: {value: 0, tolerance: 0}
      layer_height_max_error_mm: {value: 0, tolerance: 0}
      path_completion: {value: 0, tolerance: 0}
      sim_duration_s: {value: 0, tolerance: 0}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
