# The published numbers of Bratina et al., "Mobile Robot Localization Based on the
# PSO Algorithm with Local Minima Avoiding the Fitness Function", Sensors 2025, 25,
# 6283. `psoloc-lab bench paper` reads this file at run time and prints each value next
# to psoloc's measurement. Only numbers and table references live here.
#
# Each entry: key -> {value, unit, ref}. Keys are what the bench looks up; a key
# missing here shows as "n/a" in the report.
# Transcription notes (the paper's tables, as printed):
#  - Table 2, rows NP 50/Ni 80, NP 30/Ni 80 and NP 30/Ni 120: the printed Q_eP1
#    does not equal Eq. (7) of the printed columns; the printed Q_eP1 is kept.
#  - Table 4, odometry averages: the printed averages (7.42, 7.83, 6.7) differ from
#    the mean of the printed per-pose rows (7.43, 6.71, 9.26); both are kept.
#  - Table 5 was measured in the real lab at M5 over 10 trials; psoloc measures the
#    simulated trap-prone pose P1 instead (the paper's Section 3.3.1 pose).
#  - Section 3.3.5 reports obstacles qualitatively only (no numbers).
source: "Bratina et al., Sensors 2025, 25(20), 6283, doi:10.3390/s25206283"
values:
  # Section 3.2 sanity checks of Eq. (6), simulation, M1..M7.
  sim.qe.pcl5_pcc5: {value: 2.25, unit: "", ref: "Sec. 3.2 (Eq. 6), pcL 5 %, pcc 5 %"}
  sim.qe.pcl10_pcc10: {value: 4.26, unit: "", ref: "Sec. 3.2 (Eq. 6), pcL 10 %, pcc 10 %"}

  # Table 2: Q_eP1 (Eq. 7) at P1 for NP x Ni; also the printed columns.
  table2.np70.ni20.qe: {value: 2.01, unit: "", ref: "Table 2"}
  table2.np70.ni40.qe: {value: 1.95, unit: "", ref: "Table 2"}
  table2.np70.ni60.qe: {value: 2.23, unit: "", ref: "Table 2"}
  table2.np70.ni80.qe: {value: 2.33, unit: "", ref: "Table 2"}
  table2.np70.ni100.qe: {value: 1.79, unit: "", ref: "Table 2"}
  table2.np70.ni120.qe: {value: 2.21, unit: "", ref: "Table 2"}
  table2.np70.ni140.qe: {value: 2.31, unit: "", ref: "Table 2"}
  table2.np70.ni160.qe: {value: 2.25, unit: "", ref: "Table 2"}
  table2.np50.ni20.qe: {value: 1.93, unit: "", ref: "Table 2"}
  table2.np50.ni40.qe: {value: 6.49, unit: "", ref: "Table 2"}
  table2.np50.ni60.qe: {value: 2.08, unit: "", ref: "Table 2"}
  table2.np50.ni80.qe: {value: 1.85, unit: "", ref: "Table 2"}
  table2.np50.ni100.qe: {value: 1.69, unit: "", ref: "Table 2"}
  table2.np50.ni120.qe: {value: 2.43, unit: "", ref: "Table 2"}
  table2.np50.ni140.qe: {value: 2.40, unit: "", ref: "Table 2"}
  table2.np50.ni160.qe: {value: 2.14, unit: "", ref: "Table 2"}
  table2.np30.ni20.qe: {value: 5.06, unit: "", ref: "Table 2"}
  table2.np30.ni40.qe: {value: 2.23, unit: "", ref: "Table 2"}
  table2.np30.ni60.qe: {value: 2.68, unit: "", ref: "Table 2"}
  table2.np30.ni80.qe: {value: 2.26, unit: "", ref: "Table 2"}
  table2.np30.ni100.qe: {value: 2.55, unit: "", ref: "Table 2"}
  table2.np30.ni120.qe: {value: 2.60, unit: "", ref: "Table 2"}
  table2.np30.ni140.qe: {value: 2.23, unit: "", ref: "Table 2"}
  table2.np30.ni160.qe: {value: 2.35, unit: "", ref: "Table 2"}
  table2.np70.ni20.repeated: {value: 2.05, unit: "", ref: "Table 2"}
  table2.np70.ni40.repeated: {value: 2.30, unit: "", ref: "Table 2"}
  table2.np70.ni60.repeated: {value: 2.85, unit: "", ref: "Table 2"}
  table2.np70.ni80.repeated: {value: 2.45, unit: "", ref: "Table 2"}
  table2.np70.ni100.repeated: {value: 1.29, unit: "", ref: "Table 2"}
  table2.np70.ni120.repeated: {value: 1.95, unit: "", ref: "Table 2"}
  table2.np70.ni140.repeated: {value: 2.35, unit: "", ref: "Table 2"}
  table2.np70.ni160.repeated: {value: 2.10, unit: "", ref: "Table 2"}
  table2.np50.ni20.repeated: {value: 2.31, unit: "", ref: "Table 2"}
  table2.np50.ni40.repeated: {value: 3.78, unit: "", ref: "Table 2"}
  table2.np50.ni60.repeated: {value: 2.05, unit: "", ref: "Table 2"}
  table2.np50.ni80.repeated: {value: 3.41, unit: "", ref: "Table 2"}
  table2.np50.ni100.repeated: {value: 1.95, unit: "", ref: "Table 2"}
  table2.np50.ni120.repeated: {value: 2.85, unit: "", ref: "Table 2"}
  table2.np50.ni140.repeated: {value: 2.80, unit: "", ref: "Table 2"}
  table2.np50.ni160.repeated: {value: 1.65, unit: "", ref: "Table 2"}
  table2.np30.ni20.repeated: {value: 4.55, unit: "", ref: "Table 2"}
  table2.np30.ni40.repeated: {value: 3.15, unit: "", ref: "Table 2"}
  table2.np30.ni60.repeated: {value: 3.15, unit: "", ref: "Table 2"}
  table2.np30.ni80.repeated: {value: 3.05, unit: "", ref: "Table 2"}
  table2.np30.ni100.repeated: {value: 3.30, unit: "", ref: "Table 2"}
  table2.np30.ni120.repeated: {value: 2.50, unit: "", ref: "Table 2"}
  table2.np30.ni140.repeated: {value: 2.00, unit: "", ref: "Table 2"}
  table2.np30.ni160.repeated: {value: 2.50, unit: "", ref: "Table 2"}

  # Table 3: FOV sweep (real lab, handheld map, MATLAB timings).
  table3.fov60.te_s: {value: 1.12, unit: "s", ref: "Table 3"}
  table3.fov44.te_s: {value: 0.98, unit: "s", ref: "Table 3"}
  table3.fov28.te_s: {value: 0.78, unit: "s", ref: "Table 3"}
  table3.fov20.te_s: {value: 0.61, unit: "s", ref: "Table 3"}
  table3.fov12.te_s: {value: 0.54, unit: "s", ref: "Table 3"}
  table3.fov60.repeated: {value: 1.28, unit: "", ref: "Table 3"}
  table3.fov44.repeated: {value: 1.71, unit: "", ref: "Table 3"}
  table3.fov28.repeated: {value: 1.71, unit: "", ref: "Table 3"}
  table3.fov20.repeated: {value: 2.48, unit: "", ref: "Table 3"}
  table3.fov12.repeated: {value: 1.00, unit: "", ref: "Table 3"}
  table3.fov60.qe: {value: 3.69, unit: "", ref: "Table 3"}
  table3.fov44.qe: {value: 2.88, unit: "", ref: "Table 3"}
  table3.fov28.qe: {value: 3.12, unit: "", ref: "Table 3"}
  table3.fov20.qe: {value: 2.95, unit: "", ref: "Table 3"}
  table3.fov12.qe: {value: 6.31, unit: "", ref: "Table 3"}
  table3.fov60.to_s: {value: 2.55, unit: "s", ref: "Table 3 (Eq. 8)"}
  table3.fov44.to_s: {value: 2.66, unit: "s", ref: "Table 3 (Eq. 8)"}
  table3.fov28.to_s: {value: 2.11, unit: "s", ref: "Table 3 (Eq. 8)"}
  table3.fov20.to_s: {value: 2.12, unit: "s", ref: "Table 3 (Eq. 8)"}
  table3.fov12.to_s: {value: 1.08, unit: "s", ref: "Table 3 (Eq. 8)"}

  # Table 4: odometry vs PSO-ALM along M1..M7 (real lab).
  table4.odometry.m1.dx_cm: {value: 0, unit: "cm", ref: "Table 4"}
  table4.odometry.m1.dy_cm: {value: 0, unit: "cm", ref: "Table 4"}
  table4.odometry.m1.dw_deg: {value: 0, unit: "deg", ref: "Table 4"}
  table4.odometry.m2.dx_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.odometry.m2.dy_cm: {value: 4, unit: "cm", ref: "Table 4"}
  table4.odometry.m2.dw_deg: {value: 8.3, unit: "deg", ref: "Table 4"}
  table4.odometry.m3.dx_cm: {value: 8, unit: "cm", ref: "Table 4"}
  table4.odometry.m3.dy_cm: {value: 4, unit: "cm", ref: "Table 4"}
  table4.odometry.m3.dw_deg: {value: 10.0, unit: "deg", ref: "Table 4"}
  table4.odometry.m4.dx_cm: {value: 13, unit: "cm", ref: "Table 4"}
  table4.odometry.m4.dy_cm: {value: 14, unit: "cm", ref: "Table 4"}
  table4.odometry.m4.dw_deg: {value: 9.7, unit: "deg", ref: "Table 4"}
  table4.odometry.m5.dx_cm: {value: 9, unit: "cm", ref: "Table 4"}
  table4.odometry.m5.dy_cm: {value: 13, unit: "cm", ref: "Table 4"}
  table4.odometry.m5.dw_deg: {value: 9.2, unit: "deg", ref: "Table 4"}
  table4.odometry.m6.dx_cm: {value: 4, unit: "cm", ref: "Table 4"}
  table4.odometry.m6.dy_cm: {value: 2, unit: "cm", ref: "Table 4"}
  table4.odometry.m6.dw_deg: {value: 9.2, unit: "deg", ref: "Table 4"}
  table4.odometry.m7.dx_cm: {value: 17, unit: "cm", ref: "Table 4"}
  table4.odometry.m7.dy_cm: {value: 10, unit: "cm", ref: "Table 4"}
  table4.odometry.m7.dw_deg: {value: 18.4, unit: "deg", ref: "Table 4"}
  table4.odometry.avg.dx_cm: {value: 7.42, unit: "cm", ref: "Table 4 (printed average)"}
  table4.odometry.avg.dy_cm: {value: 7.83, unit: "cm", ref: "Table 4 (printed average)"}
  table4.odometry.avg.dw_deg: {value: 6.7, unit: "deg", ref: "Table 4 (printed average)"}
  table4.pso_alm.m1.dx_cm: {value: 3, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m1.dy_cm: {value: 2, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m1.dw_deg: {value: 2.8, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m2.dx_cm: {value: 4, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m2.dy_cm: {value: 3, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m2.dw_deg: {value: 3.4, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m3.dx_cm: {value: 9, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m3.dy_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m3.dw_deg: {value: 2.2, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m4.dx_cm: {value: 3, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m4.dy_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m4.dw_deg: {value: 4.2, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m5.dx_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m5.dy_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m5.dw_deg: {value: 0.4, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m6.dx_cm: {value: 3, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m6.dy_cm: {value: 8, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m6.dw_deg: {value: 3.7, unit: "deg", ref: "Table 4"}
  table4.pso_alm.m7.dx_cm: {value: 1, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m7.dy_cm: {value: 8, unit: "cm", ref: "Table 4"}
  table4.pso_alm.m7.dw_deg: {value: 3.7, unit: "deg", ref: "Table 4"}
  table4.pso_alm.avg.dx_cm: {value: 3.43, unit: "cm", ref: "Table 4 (average)"}
  table4.pso_alm.avg.dy_cm: {value: 3.43, unit: "cm", ref: "Table 4 (average)"}
  table4.pso_alm.avg.dw_deg: {value: 2.92, unit: "deg", ref: "Table 4 (average)"}

  # Table 5: local-minimum count and times (real lab, M5, 10 trials, Python).
  table5.pso.lm_percent: {value: 60.8, unit: "%", ref: "Table 5"}
  table5.ga.lm_percent: {value: 48.2, unit: "%", ref: "Table 5"}
  table5.geo.lm_percent: {value: 80.0, unit: "%", ref: "Table 5"}
  table5.pso_alm.lm_percent: {value: 0, unit: "%", ref: "Table 5"}
  table5.ga_alm.lm_percent: {value: 0, unit: "%", ref: "Table 5"}
  table5.geo_alm.lm_percent: {value: 0, unit: "%", ref: "Table 5"}
  table5.pso.best_dx_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.pso.best_dy_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.pso.best_dw_deg: {value: 0.4, unit: "deg", ref: "Table 5"}
  table5.ga.best_dx_cm: {value: 2, unit: "cm", ref: "Table 5"}
  table5.ga.best_dy_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.ga.best_dw_deg: {value: 1.2, unit: "deg", ref: "Table 5"}
  table5.geo.best_dx_cm: {value: 4, unit: "cm", ref: "Table 5"}
  table5.geo.best_dy_cm: {value: 4, unit: "cm", ref: "Table 5"}
  table5.geo.best_dw_deg: {value: 1.7, unit: "deg", ref: "Table 5"}
  table5.pso_alm.best_dx_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.pso_alm.best_dy_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.pso_alm.best_dw_deg: {value: 0.4, unit: "deg", ref: "Table 5"}
  table5.ga_alm.best_dx_cm: {value: 2, unit: "cm", ref: "Table 5"}
  table5.ga_alm.best_dy_cm: {value: 1, unit: "cm", ref: "Table 5"}
  table5.ga_alm.best_dw_deg: {value: 1.2, unit: "deg", ref: "Table 5"}
  table5.geo_alm.best_dx_cm: {value: 4, unit: "cm", ref: "Table 5"}
  table5.geo_alm.best_dy_cm: {value: 4, unit: "cm", ref: "Table 5"}
  table5.geo_alm.best_dw_deg: {value: 1.7, unit: "deg", ref: "Table 5"}
  table5.pso.time_min_s: {value: 0.2, unit: "s", ref: "Table 5 (Python)"}
  table5.pso.time_max_s: {value: 0.3, unit: "s", ref: "Table 5 (Python)"}
  table5.ga.time_min_s: {value: 0.6, unit: "s", ref: "Table 5 (Python)"}
  table5.ga.time_max_s: {value: 1.2, unit: "s", ref: "Table 5 (Python)"}
  table5.geo.time_min_s: {value: 0.4, unit: "s", ref: "Table 5 (Python)"}
  table5.geo.time_max_s: {value: 0.6, unit: "s", ref: "Table 5 (Python)"}
  table5.pso_alm.time_min_s: {value: 0.5, unit: "s", ref: "Table 5 (Python)"}
  table5.pso_alm.time_max_s: {value: 1.0, unit: "s", ref: "Table 5 (Python)"}
  table5.ga_alm.time_min_s: {value: 1.8, unit: "s", ref: "Table 5 (Python)"}
  table5.ga_alm.time_max_s: {value: 4.8, unit: "s", ref: "Table 5 (Python)"}
  table5.geo_alm.time_min_s: {value: 1.3, unit: "s", ref: "Table 5 (Python)"}
  table5.geo_alm.time_max_s: {value: 2.6, unit: "s", ref: "Table 5 (Python)"}

  # Section 3.3.4 and 3.3.3, real lab (not reproducible in simulation; for context).
  lab.qe.handheld: {value: 2.88, unit: "", ref: "Sec. 3.3.4 (handheld map)"}
  lab.qe.ransac: {value: 11.14, unit: "", ref: "Sec. 3.3.4 (ORB-SLAM2 + RANSAC map)"}
  lab.ransac.corner_error_percent: {value: 15, unit: "%", ref: "Sec. 3.3.4 (RANSAC corner accuracy, likened to pcc)"}
  # Fig. 12 / Sec. 4: final fitness of both P1 runs after 160 iterations.
  fig12.final_fitness_low_m: {value: 0.132, unit: "m", ref: "Sec. 4 (Fig. 12)"}
  fig12.final_fitness_high_m: {value: 0.136, unit: "m", ref: "Sec. 4 (Fig. 12)"}
