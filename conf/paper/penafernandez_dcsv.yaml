# @package _global_
# Pena Fernandez, Control of flexible manipulator robots based on dynamic confined space of velocities:
# dynamic programming approach (JRC). Brief: ../shared/papers/penafernandez_dcsv.md.
# CASE 1: (K, C) = (1e11, 1e4), Radau per sample; CASE 2: (K, C) = (9.025, 6.650), RK4 at the sample.
defaults:
  - /model: ur5_flexible
  - /controller: lpv_mpc   # the default, so that controller.horizon=... composes on the command line
  - /integrator: rk4
  - /trajectory: line_se3

sim:
  duration: 2.0
  initial: desired

paper:
  key: penafernandez_dcsv
  title: "Control of flexible manipulator robots based on dynamic confined space of velocities: dynamic programming approach"
  citation: >-
    Pena Fernandez, C. A. Control of Flexible Manipulator Robots Based on Dynamic Confined Space of
    Velocities: Dynamic Programming Approach. Journal of Robotics and Control (JRC), ISSN 2715-5072.
  experiments:
    aux02_case1:
      kind: simulate_dcsv
      description: law (1)+(2), K_p = 10, K_i = 0, K_d = 18; CASE 1 (K, C) = (1e11, 1e4)
      overrides: [controller=aux02, model.K=1.0e11, model.C=1.0e4, integrator=radau_hold]
    aux02_case2:
      kind: simulate_dcsv
      description: law (1)+(2); CASE 2 (K, C) = (9.025, 6.650)
      overrides: [controller=aux02, model.K=9.025, model.C=6.650, integrator=rk4]
    aux16_case1:
      kind: simulate_dcsv
      description: LPV-MPC (17)-(21), N = 2, N_p = 2; CASE 1
      overrides: [controller=lpv_mpc, controller.horizon=2, controller.polya_degree=2, model.K=1.0e11,
                  model.C=1.0e4, integrator=radau_hold]
    aux16_case2:
      kind: simulate_dcsv
      description: LPV-MPC (17)-(21), N = 2, N_p = 2; CASE 2
      overrides: [controller=lpv_mpc, controller.horizon=2, controller.polya_degree=2, model.K=9.025,
                  model.C=6.650, integrator=rk4]
    aux16N_case1:
      kind: simulate_dcsv
      description: LPV-MPC (17)-(21), N = 3, N_p = 5; CASE 1
      overrides: [controller=lpv_mpc, controller.horizon=3, controller.polya_degree=5, model.K=1.0e11,
                  model.C=1.0e4, integrator=radau_hold]
    aux16N_case2:
      kind: simulate_dcsv
      description: LPV-MPC (17)-(21), N = 3, N_p = 5; CASE 2
      overrides: [controller=lpv_mpc, controller.horizon=3, controller.polya_degree=5, model.K=9.025,
                  model.C=6.650, integrator=rk4]
    polya:
      kind: polya_example
      description: Theorem 1 and the P3 bound of Algorithm 1 on polynomials with known answers

  figures:
    fig5:
      kind: paths_3d
      experiments: [aux02_case1, aux02_case2, aux16_case1, aux16_case2, aux16N_case1, aux16N_case2]
      labels: {aux02_case1: aux02 CASE 1, aux02_case2: aux02 CASE 2, aux16_case1: aux16 CASE 1,
               aux16_case2: aux16 CASE 2, aux16N_case1: aux16N CASE 1, aux16N_case2: aux16N CASE 2}
      start: [-0.4872, 0.5672, 0.1487]
      end: [-0.4872, 0.256, 0.589]
      title: "Fig. 5: end-effector paths (world frame of the scene) and position errors"
    fig6:
      kind: violation_panels
      experiments: [aux16_case1, aux16_case2, aux16N_case1, aux16N_case2]
      labels: {aux16_case1: aux16 CASE 1, aux16_case2: aux16 CASE 2, aux16N_case1: aux16N CASE 1,
               aux16N_case2: aux16N CASE 2}
      panels:
        - {experiments: [aux16_case1, aux16_case2], title: "(a) aux16 (N = N_p = 2); paper scale 1e-6"}
        - {experiments: [aux16N_case1, aux16N_case2], title: "(b) aux16N (N = 3, N_p = 5); paper scale 1e-10"}
      title: "Fig. 6: kinematic-constraint violation ||A^T(q) q'||_inf"
    fig3:
      kind: stick_figures
      experiments: [aux02_case2]
      times: [0.0, 0.4, 0.8, 1.2, 1.6, 2.0]
      title: "Fig. 3: aux02, CASE 2 (stick figures; the paper's CoppeliaSim snapshots)"
    fig4:
      kind: stick_figures
      experiments: [aux16N_case1]
      times: [0.0, 0.4, 0.8, 1.2, 1.6, 2.0]
      title: "Fig. 4: aux16N (N = 3, N_p = 5), CASE 1 (stick figures)"
    polya:
      experiments: [polya]
      title: "Theorem 1: smallest coefficient of (sum theta)^N p against the Polya degree N"
      panels:
        - {y: [min_coefficient_a], xlabel: "Polya degree N", ylabel: "min coefficient, p_a (positive on the simplex)"}
        - {y: [min_coefficient_b], xlabel: "Polya degree N", ylabel: "min coefficient, p_b (negative at the centre)"}
