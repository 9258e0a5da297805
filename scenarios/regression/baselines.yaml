# Baselines of the regression gate (ppfc-sim check). Rewritten on purpose by
# scripts/rebaseline.sh on 2026-12-16; tolerances are 5 % of each value with a
# floor per unit, zero for counts. Edit a tolerance by hand when it needs a reason.
scenarios:
  raster:
    file: raster.yaml
    metrics:
      position_rms_mm: {value: 0.1999497107591573, tolerance: 0.009997485537957866}
      tracking_rms_mm: {value: 0.2412037395688248, tolerance: 0.01206018697844124}
      tracking_max_mm: {value: 0.6823536459164833, tolerance: 0.03411768229582417}
      angle_rms_deg: {value: 0.29574896655745225, tolerance: 0.014787448327872613}
      angle_max_deg: {value: 0.8039701185584325, tolerance: 0.040198505927921624}
      layer_height_rms_error_mm: {value: 0.005041357426982634, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.020125898009921702, tolerance: 0.005}
      path_completion: {value: 0.9964503080983678, tolerance: 0.005}
      path_coverage: {value: 0.9964503080983678, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.974170263059763, tolerance: 0.2987085131529882}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 11.999999999998789, tolerance: 0.5999999999999395}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  spiral:
    file: spiral.yaml
    metrics:
      position_rms_mm: {value: 0.2983519335057731, tolerance: 0.014917596675288657}
      tracking_rms_mm: {value: 0.47390763920465856, tolerance: 0.02369538196023293}
      tracking_max_mm: {value: 0.9337634662358664, tolerance: 0.04668817331179332}
      angle_rms_deg: {value: 0.42652936761978344, tolerance: 0.021326468380989172}
      angle_max_deg: {value: 0.8413097940972402, tolerance: 0.042065489704862014}
      layer_height_rms_error_mm: {value: 0.004979005829409937, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.020013645396293522, tolerance: 0.005}
      path_completion: {value: 0.7499776834870431, tolerance: 0.005}
      path_coverage: {value: 0.7499776834870431, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.166209605057784, tolerance: 0.2583104802528892}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 11.019999999999332, tolerance: 0.5509999999999666}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  figure_eight:
    file: figure_eight.yaml
    metrics:
      position_rms_mm: {value: 0.28877700428589803, tolerance: 0.014438850214294903}
      tracking_rms_mm: {value: 0.36911057838622013, tolerance: 0.018455528919311008}
      tracking_max_mm: {value: 0.7514342855915496, tolerance: 0.03757171427957748}
      angle_rms_deg: {value: 0.37034028622076237, tolerance: 0.01851701431103812}
      angle_max_deg: {value: 0.7725690964074241, tolerance: 0.03862845482037121}
      layer_height_rms_error_mm: {value: 0.007555100983379689, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.020044631978268748, tolerance: 0.005}
      path_completion: {value: 0.8893157491618712, tolerance: 0.005}
      path_coverage: {value: 0.8908814093594501, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 6.160880699037692, tolerance: 0.30804403495188465}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 10.079999999999853, tolerance: 0.5039999999999927}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
  noisy_sensor:
    file: noisy_sensor.yaml
    metrics:
      position_rms_mm: {value: 0.2001534012173718, tolerance: 0.010007670060868591}
      tracking_rms_mm: {value: 0.24079303988624215, tolerance: 0.012039651994312109}
      tracking_max_mm: {value: 0.6921079674736644, tolerance: 0.034605398373683226}
      angle_rms_deg: {value: 0.29547057987155595, tolerance: 0.014773528993577797}
      angle_max_deg: {value: 0.8020103247120097, tolerance: 0.040100516235600486}
      layer_height_rms_error_mm: {value: 0.006949906359828182, tolerance: 0.005}
      layer_height_max_error_mm: {value: 0.018028159738327287, tolerance: 0.005}
      path_completion: {value: 1.0000000000000007, tolerance: 0.005}
      path_coverage: {value: 1.0000000000000007, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.988189990031859, tolerance: 0.29940949950159296}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 12.149999999998705, tolerance: 0.6074999999999353}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
