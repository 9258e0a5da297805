# Baselines of the regression gate (ppfc-sim check). Rewritten on purpose by
# scripts/rebaseline.sh on 2026-12-24. Each tolerance is its metric's rule
# (app/metrics/metric_facts.cpp): 5 % of the value with a floor far below it,
# a path's part within 0.005, no change for safety counts. Edit a tolerance by
# hand when it needs a reason.
# Why on 2026-12-24: the rangefinder's clock no longer drifts by rounding
# (run/rangefinder.hpp: sample n at n / rate_hz, due times that allow the
# plant clock's rounding). Before, from about 12 s of a run a sample fell due
# 1e-12 s after the control instant that should take it and was taken, or
# delivered, one step late. Of this gate it moved noisy_sensor (50 Hz, 20 ms
# latency: layer height rms +0.09 %) and lab_raster (200 Hz, 5 ms latency:
# tracking rms -1.5 %, angle rms +1.9 %); the other entries end before 12 s
# and did not move. Their values are this day's run, as before the fix: they
# had moved within their tolerances since 2026-12-16.
# And bead_on_target now measures each stretch of the intended bead against
# the bead laid for it (metrics/skin_metrics.hpp): a neighbouring line's or a
# crossing's bead no longer counts. It moved raster -0.01 %, spiral -1.9 %,
# figure_eight -3.8 %, plus_figure_eight -2.3 %, lab_raster -0.2 %.
# Also on 2026-12-24: the entries lab_plus_raster (PPFC+ under the lab preset)
# and lab_clik_raster (the CLIK baseline under it, overlays/clik.yaml), and on
# every entry the metrics not gated before (bead_placement_max_mm,
# true_gap_max_error_mm, true_angle_max_deg, bead_volume_cv,
# torque_clipping_steps, sensor_invalid_readings, sensor_nan_readings,
# solves_not_converged), their values this day's run; the other values did
# not move.
scenarios:
  raster:
    file: raster.yaml
    metrics:
      bead_placement_rms_mm: {value: 0.4282830723197231, tolerance: 0.021414153615986156}
      bead_on_target: {value: 0.9692266949152578, tolerance: 0.04846133474576289}
      true_gap_rms_error_mm: {value: 0.005043823106329794, tolerance: 0.00025219115531648973}
      position_rms_mm: {value: 0.199925488412778, tolerance: 0.0099962744206389}
      tracking_rms_mm: {value: 0.24128922737939978, tolerance: 0.01206446136896999}
      tracking_max_mm: {value: 0.6821855653492184, tolerance: 0.03410927826746092}
      angle_rms_deg: {value: 0.2953448903231682, tolerance: 0.01476724451615841}
      angle_max_deg: {value: 0.8017632895662349, tolerance: 0.04008816447831175}
      layer_height_rms_error_mm: {value: 0.005043823106331927, tolerance: 0.00025219115531659636}
      layer_height_max_error_mm: {value: 0.020125896936163755, tolerance: 0.0010062948468081878}
      path_completion: {value: 0.9964503080983678, tolerance: 0.005}
      path_coverage: {value: 0.9964503080983678, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.9726406964813465, tolerance: 0.29863203482406736}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 11.999999999998789, tolerance: 0.5999999999999395}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 1.0460384533242586, tolerance: 0.05230192266621293}
      true_gap_max_error_mm: {value: 0.020125896936120713, tolerance: 0.0010062948468060357}
      true_angle_max_deg: {value: 1.0857007663924987, tolerance: 0.05428503831962494}
      bead_volume_cv: {value: 0.398614232946857, tolerance: 0.01993071164734285}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 20, tolerance: 1}
  spiral:
    file: spiral.yaml
    metrics:
      bead_placement_rms_mm: {value: 0.478281924231561, tolerance: 0.023914096211578053}
      bead_on_target: {value: 0.8819791666666849, tolerance: 0.04409895833333424}
      true_gap_rms_error_mm: {value: 0.00497205014900073, tolerance: 0.0002486025074500365}
      position_rms_mm: {value: 0.29740907800695776, tolerance: 0.014870453900347889}
      tracking_rms_mm: {value: 0.47384342659291895, tolerance: 0.023692171329645947}
      tracking_max_mm: {value: 0.9215615907327308, tolerance: 0.04607807953663654}
      angle_rms_deg: {value: 0.4260905497602106, tolerance: 0.02130452748801053}
      angle_max_deg: {value: 0.8409573869365169, tolerance: 0.04204786934682585}
      layer_height_rms_error_mm: {value: 0.004972050148994734, tolerance: 0.0002486025074497367}
      layer_height_max_error_mm: {value: 0.020013644147300537, tolerance: 0.001000682207365027}
      path_completion: {value: 0.751640274278804, tolerance: 0.005}
      path_coverage: {value: 0.751640274278804, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.164022492937478, tolerance: 0.2582011246468739}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 11.019999999999332, tolerance: 0.5509999999999666}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 1.1831953345248827, tolerance: 0.05915976672624414}
      true_gap_max_error_mm: {value: 0.02001364414721022, tolerance: 0.001000682207360511}
      true_angle_max_deg: {value: 1.093822925320148, tolerance: 0.0546911462660074}
      bead_volume_cv: {value: 0.21744944576271205, tolerance: 0.010872472288135603}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 13, tolerance: 0.65}
  figure_eight:
    file: figure_eight.yaml
    metrics:
      bead_placement_rms_mm: {value: 0.5660754819181117, tolerance: 0.02830377409590559}
      bead_on_target: {value: 0.7539299242424528, tolerance: 0.03769649621212264}
      true_gap_rms_error_mm: {value: 0.0075520494386395265, tolerance: 0.00037760247193197635}
      position_rms_mm: {value: 0.2887995626789979, tolerance: 0.014439978133949897}
      tracking_rms_mm: {value: 0.3689180333601794, tolerance: 0.01844590166800897}
      tracking_max_mm: {value: 0.7514063695937714, tolerance: 0.03757031847968857}
      angle_rms_deg: {value: 0.3701365282783535, tolerance: 0.01850682641391768}
      angle_max_deg: {value: 0.7724659275060032, tolerance: 0.03862329637530016}
      layer_height_rms_error_mm: {value: 0.007552049438630251, tolerance: 0.0003776024719315126}
      layer_height_max_error_mm: {value: 0.020044631283660748, tolerance: 0.0010022315641830374}
      path_completion: {value: 0.8908116066412225, tolerance: 0.005}
      path_coverage: {value: 0.8923772668388014, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 6.163862462507739, tolerance: 0.30819312312538694}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 10.079999999999853, tolerance: 0.5039999999999927}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 1.0996001839915042, tolerance: 0.054980009199575214}
      true_gap_max_error_mm: {value: 0.02004463128370054, tolerance: 0.001002231564185027}
      true_angle_max_deg: {value: 0.9124788107104161, tolerance: 0.04562394053552081}
      bead_volume_cv: {value: 0.22342591233903802, tolerance: 0.011171295616951902}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 12, tolerance: 0.6000000000000001}
  noisy_sensor:
    file: noisy_sensor.yaml
    metrics:
      bead_placement_rms_mm: {value: 0.4309426001858528, tolerance: 0.02154713000929264}
      bead_on_target: {value: 0.9678495762711893, tolerance: 0.048392478813559466}
      true_gap_rms_error_mm: {value: 0.006945800878314514, tolerance: 0.00034729004391572576}
      position_rms_mm: {value: 0.19975492497930789, tolerance: 0.009987746248965396}
      tracking_rms_mm: {value: 0.24235018182247303, tolerance: 0.012117509091123652}
      tracking_max_mm: {value: 0.6819733795662312, tolerance: 0.03409866897831156}
      angle_rms_deg: {value: 0.29525119268986577, tolerance: 0.01476255963449329}
      angle_max_deg: {value: 0.7912842194033154, tolerance: 0.03956421097016577}
      layer_height_rms_error_mm: {value: 0.0069458008783148915, tolerance: 0.0003472900439157446}
      layer_height_max_error_mm: {value: 0.018179841663320206, tolerance: 0.0009089920831660104}
      path_completion: {value: 1.0000000000000007, tolerance: 0.005}
      path_coverage: {value: 1.0000000000000007, tolerance: 0.005}
      speed_along_path_max_mm_s: {value: 5.989119119863301, tolerance: 0.29945595599316505}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 12.149999999998705, tolerance: 0.6074999999999353}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 1.0473356699641405, tolerance: 0.05236678349820703}
      true_gap_max_error_mm: {value: 0.018179841663293207, tolerance: 0.0009089920831646604}
      true_angle_max_deg: {value: 1.0824994515846633, tolerance: 0.05412497257923317}
      bead_volume_cv: {value: 0.3973686442115916, tolerance: 0.019868432210579583}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 40, tolerance: 2}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 16, tolerance: 0.8}
  plus_raster:
    file: raster.yaml
    overlays: [../tuned/plus.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.33825626710898987, tolerance: 0.016912813355449495}
      bead_on_target: {value: 0.6065677966101515, tolerance: 0.030328389830507577}
      true_gap_rms_error_mm: {value: 0.004673763471156798, tolerance: 0.00023368817355783988}
      position_rms_mm: {value: 0.11901663386254545, tolerance: 0.005950831693127273}
      tracking_rms_mm: {value: 0.005262996357698823, tolerance: 0.00026314981788494115}
      tracking_max_mm: {value: 0.015149297816787989, tolerance: 0.0007574648908393994}
      angle_rms_deg: {value: 0.08648291500419589, tolerance: 0.004324145750209794}
      angle_max_deg: {value: 0.212226380566019, tolerance: 0.010611319028300951}
      layer_height_rms_error_mm: {value: 0.004673763471165276, tolerance: 0.0002336881735582638}
      layer_height_max_error_mm: {value: 0.01208403728405669, tolerance: 0.0006042018642028346}
      path_completion: {value: 1.0000000000000007, tolerance: 0.005}
      path_coverage: {value: 1.0000000000000007, tolerance: 0.005}
      speed_along_path_p5_mm_s: {value: 5.917829857025873, tolerance: 0.2958914928512936}
      speed_along_path_max_mm_s: {value: 6.434026333688848, tolerance: 0.32170131668444246}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 5.0600000000000245, tolerance: 0.2530000000000012}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 0.5701282778939641, tolerance: 0.02850641389469821}
      true_gap_max_error_mm: {value: 0.012084037284127595, tolerance: 0.0006042018642063798}
      true_angle_max_deg: {value: 0.8311600518320806, tolerance: 0.04155800259160403}
      bead_volume_cv: {value: 0.011441753652717131, tolerance: 0.0005720876826358566}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 0, tolerance: 0}
  plus_spiral:
    file: spiral.yaml
    overlays: [../tuned/plus.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.3273822149601316, tolerance: 0.01636911074800658}
      bead_on_target: {value: 0.6287499999999948, tolerance: 0.03143749999999974}
      true_gap_rms_error_mm: {value: 0.003794330229480132, tolerance: 0.0001897165114740066}
      position_rms_mm: {value: 0.07367955985285086, tolerance: 0.0036839779926425434}
      tracking_rms_mm: {value: 0.005488914001336346, tolerance: 0.0002744457000668173}
      tracking_max_mm: {value: 0.01562622284380838, tolerance: 0.000781311142190419}
      angle_rms_deg: {value: 0.071836215566955, tolerance: 0.0035918107783477504}
      angle_max_deg: {value: 0.24448160207128847, tolerance: 0.012224080103564424}
      layer_height_rms_error_mm: {value: 0.003794330229488709, tolerance: 0.00018971651147443546}
      layer_height_max_error_mm: {value: 0.011291516828410009, tolerance: 0.0005645758414205004}
      path_completion: {value: 0.998357967730763, tolerance: 0.005}
      path_coverage: {value: 0.9999999999999934, tolerance: 0.005}
      speed_along_path_p5_mm_s: {value: 5.978045092131847, tolerance: 0.29890225460659237}
      speed_along_path_max_mm_s: {value: 6.3490268544748325, tolerance: 0.31745134272374165}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 5.190000000000068, tolerance: 0.2595000000000034}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 0.5790414283801059, tolerance: 0.028952071419005295}
      true_gap_max_error_mm: {value: 0.011291516828469423, tolerance: 0.0005645758414234711}
      true_angle_max_deg: {value: 0.7900454537457102, tolerance: 0.03950227268728551}
      bead_volume_cv: {value: 0.01453478599270298, tolerance: 0.0007267392996351491}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 3, tolerance: 0.15000000000000002}
  plus_figure_eight:
    file: figure_eight.yaml
    overlays: [../tuned/plus.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.3341894091459332, tolerance: 0.01670947045729666}
      bead_on_target: {value: 0.6299715909090914, tolerance: 0.03149857954545457}
      true_gap_rms_error_mm: {value: 0.0031881526953473965, tolerance: 0.00015940763476736983}
      position_rms_mm: {value: 0.15486049583285932, tolerance: 0.007743024791642967}
      tracking_rms_mm: {value: 0.005358140507007281, tolerance: 0.00026790702535036407}
      tracking_max_mm: {value: 0.020747609364869576, tolerance: 0.0010373804682434788}
      angle_rms_deg: {value: 0.05329087702514803, tolerance: 0.0026645438512574015}
      angle_max_deg: {value: 0.2549060280702528, tolerance: 0.01274530140351264}
      layer_height_rms_error_mm: {value: 0.0031881526953464194, tolerance: 0.00015940763476732098}
      layer_height_max_error_mm: {value: 0.00888517164406499, tolerance: 0.0004442585822032495}
      path_completion: {value: 0.9999999999999998, tolerance: 0.005}
      path_coverage: {value: 0.9999999999999998, tolerance: 0.005}
      speed_along_path_p5_mm_s: {value: 5.957168525223471, tolerance: 0.2978584262611736}
      speed_along_path_max_mm_s: {value: 6.2051831608862065, tolerance: 0.31025915804431037}
      backtrack_mm: {value: 0, tolerance: 0.05}
      sim_duration_s: {value: 5.790000000000268, tolerance: 0.2895000000000134}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 0.6081652192507341, tolerance: 0.030408260962536706}
      true_gap_max_error_mm: {value: 0.008885171644161917, tolerance: 0.00044425858220809586}
      true_angle_max_deg: {value: 0.787887894906514, tolerance: 0.0393943947453257}
      bead_volume_cv: {value: 0.009821461933894545, tolerance: 0.0004910730966947273}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 0, tolerance: 0}
  lab_raster:
    file: raster.yaml
    overlays: [../realism/lab.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.5030696972093339, tolerance: 0.025153484860466698}
      bead_on_target: {value: 0.9763560200797218, tolerance: 0.04881780100398609}
      true_gap_rms_error_mm: {value: 0.06988204168146087, tolerance: 0.0034941020840730435}
      true_angle_rms_deg: {value: 1.3038396477306164, tolerance: 0.06519198238653083}
      tracking_rms_mm: {value: 0.30680445284489144, tolerance: 0.015340222642244572}
      angle_rms_deg: {value: 0.32047843666978226, tolerance: 0.016023921833489115}
      layer_height_rms_error_mm: {value: 0.0698604662877343, tolerance: 0.0034930233143867155}
      path_completion: {value: 1.0000000000000002, tolerance: 0.005}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 1.4699723286563542, tolerance: 0.07349861643281771}
      true_gap_max_error_mm: {value: 0.15339409464781656, tolerance: 0.007669704732390828}
      true_angle_max_deg: {value: 2.248184472526277, tolerance: 0.11240922362631385}
      bead_volume_cv: {value: 0.322458472661598, tolerance: 0.016122923633079902}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 16, tolerance: 0.8}
  lab_plus_raster:
    file: raster.yaml
    overlays: [../realism/lab.yaml, ../tuned/plus.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.3316489304781874, tolerance: 0.01658244652390937}
      bead_on_target: {value: 0.679408147644752, tolerance: 0.033970407382237604}
      true_gap_rms_error_mm: {value: 0.04219055477266862, tolerance: 0.0021095277386334313}
      true_angle_rms_deg: {value: 1.2494390542631886, tolerance: 0.06247195271315943}
      tracking_rms_mm: {value: 0.0446660926688254, tolerance: 0.00223330463344127}
      angle_rms_deg: {value: 0.06896684126934191, tolerance: 0.003448342063467096}
      layer_height_rms_error_mm: {value: 0.042116867218498256, tolerance: 0.002105843360924913}
      path_completion: {value: 1.0000000000000002, tolerance: 0.005}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 0.5171709718032439, tolerance: 0.025858548590162195}
      true_gap_max_error_mm: {value: 0.09448835510325919, tolerance: 0.00472441775516296}
      true_angle_max_deg: {value: 2.093485669146122, tolerance: 0.1046742834573061}
      bead_volume_cv: {value: 0.026738668881461054, tolerance: 0.0013369334440730529}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 5, tolerance: 0.25}
  lab_clik_raster:
    file: raster.yaml
    overlays: [../realism/lab.yaml, overlays/clik.yaml]
    metrics:
      bead_placement_rms_mm: {value: 0.3095393930713, tolerance: 0.015476969653565001}
      bead_on_target: {value: 0.9206572592312842, tolerance: 0.04603286296156421}
      true_gap_rms_error_mm: {value: 0.06657070765245805, tolerance: 0.0033285353826229026}
      true_angle_rms_deg: {value: 1.2572501617098635, tolerance: 0.06286250808549318}
      tracking_rms_mm: {value: 0.07318123987870019, tolerance: 0.0036590619939350097}
      angle_rms_deg: {value: 0.08417587070283201, tolerance: 0.004208793535141601}
      layer_height_rms_error_mm: {value: 0.06645993865262664, tolerance: 0.0033229969326313323}
      path_completion: {value: 1.0000000000000002, tolerance: 0.005}
      joint_limit_violations: {value: 0, tolerance: 0}
      velocity_limit_violations: {value: 0, tolerance: 0}
      nozzle_contacts: {value: 0, tolerance: 0}
      solver_failures: {value: 0, tolerance: 0}
      bead_placement_max_mm: {value: 0.5622276603181543, tolerance: 0.028111383015907716}
      true_gap_max_error_mm: {value: 0.1500606833422023, tolerance: 0.007503034167110115}
      true_angle_max_deg: {value: 2.21357719161776, tolerance: 0.110678859580888}
      bead_volume_cv: {value: 0.04294695599992201, tolerance: 0.0021473477999961006}
      torque_clipping_steps: {value: 0, tolerance: 0}
      sensor_invalid_readings: {value: 0, tolerance: 0}
      sensor_nan_readings: {value: 0, tolerance: 0}
      solves_not_converged: {value: 0, tolerance: 0}
