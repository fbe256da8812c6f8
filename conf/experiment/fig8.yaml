# @package _global_
# Fig. 8: rubble field and rubble corridor, 50 seeds each, the quasi-static and the learned
# planner, w_s 3, w_dyn 0.1, epsilon 0.1 (conf/evaluate.yaml's plan.overrides), 30 s search;
# rubble_gaps and stepping_stones are scenes beyond the paper's, without paper rows.
name: fig8
kind: fig8
scenes: [rubble_field, rubble_gaps, rubble_corridor, stepping_stones]
planners: [quasi_static, learned]
seeds: 50
time_limit: 30
# Lin, Ponton, Righetti, Berenson, ICRA 2019, Fig. 8 (columns 1-12; /work/shared/paper.txt,
# the table after "Rubble Corridor Environment", rows in the order quasi-static, proposed):
# (1) planning success (2) dynamics success (3) mean tested sequences (4) dynamics objective
# (5) lin. momentum norm [kg m/s] (6) its rate [kg m/s^2] (7) ang. momentum norm [kg m^2/s]
# (8) its rate [N m] (9) RMS contact force norm [body weights] (10) contact torque [N m]
# (11) lateral contact force norm [body weights] (12) CoP distance to the boundary [m]
paper:
  rubble_field:
    quasi_static: [47/50, 47/47, 1.17, 3498.5, 12.0, 12.7, 0.472, 0.706, 0.767, 0.012, 0.062, 0.0068]
    learned: [50/50, 50/50, 1.02, 3334.2, 6.00, 9.68, 0.581, 0.559, 0.763, 0.010, 0.079, 0.0079]
  rubble_corridor:
    quasi_static: [44/50, 44/44, 1.05, 3418.7, 11.5, 11.16, 0.523, 0.618, 0.768, 0.013, 0.082, 0.0069]
    learned: [50/50, 49/50, 1.59, 2392.5, 4.38, 4.83, 1.378, 0.349, 0.631, 0.025, 0.088, 0.0173]
