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
  assumptions:
    # Inputs the text does not print or prints garbled (DESIGN.md, "Assumptions"). Every reading below was
    # made at the first build from the printed evidence cited (NOTES.md); the history does not record
    # whether claim values were looked at then, and none was re-chosen when the controls were added.
    # Alternatives that set a controller.* key exist only for the MPC runs (aux02 has no such key).
    final_configuration:
      text: "sec. V: 'C-space beginning at [0 0 0 0 0 0] and finishing at [0 0 - 3 \u00a7 0 0]' (garbled)"
      reading: "q_end = [0, 0, -pi/2, pi/2, 0, 0] (orientation constant: q2 + q3 + q4 = 0)"
      why: >-
        of the candidates with entries in {0, +-pi/2} the one whose end-effector displacement (0.392 m
        horizontal, 0.392 m up) is closest to that between the printed start and end points (0.311 m,
        0.440 m), and it keeps the orientation constant, as a straight path with no printed orientation
        change suggests (NOTES.md, "Scene placement and path"). It puts the end effector 94 mm from the
        printed end point; the target is the printed segment, so q_end enters only the rho_frozen form's
        scheduling bounds (rho along the joint-space segment): the task simplex's vertices come from the
        reference's IK, which q_end does not enter, so at the default polytope this alternative changes
        nothing.
      alternatives:
        # meets the printed end point to 1.2 mm with the same scene placement (yaw, offset unchanged);
        # it turns the orientation by -pi/3 over the motion, which LineSE3 (constant orientation) does not
        # follow: only the scheduling bounds change here
        q4_pi_over_6: ["controller.q_end=[0.0,0.0,-1.5707963267948966,0.5235987755982988,0.0,0.0]"]
    rotor_inertia:
      text: "not printed (the UR5's matrices 'are widely available in the current literature', sec. V)"
      reading: "J_m = 0.1 kg m^2 (motor-1 rotor inertia reflected to the link side)"
      why: >-
        recorded as chosen (NOTES.md, "Plant"), with no criterion written down, in the model's first commit
        (b0e9ce4), before any claim or controller of this paper existed: an order of magnitude for a
        geared UR5 base motor. It sets the joint-1 spring mode and, with rho, the only
        scheduled coefficient c = C (1/J_m + rho) of the LPV model (+-2.6 % over the polytope at 0.1)
      alternatives:
        # a light rotor makes CASE 2 stiff (C/J_m = 665 1/s): RK4 at 10 ms cannot step it, Radau can
        J_m_0_01: [model.J_m=0.01, integrator=radau_hold]
        J_m_1: [model.J_m=1.0]
    dcsv_radius:
      text: "(13) p^T C p <= V*; V*, C = diag(a, b) and Lemma 1's alpha_k, c, mu not printed (or garbled)"
      reading: "a = b = 1, V* = 25 N^2 m^2: inscribed diamond of radius 5 N m in (|K delta|, |C delta'|)"
      why: >-
        chosen (NOTES.md, "MPC") as about 10x the largest spring torque of the aux02 runs, so that the
        constraint is a safety bound that never makes the LP infeasible; it is never active in our runs
        (transmitted torque at most 0.34-0.39 N m, |K delta| <= 0.17 N m, |C delta'| <= 0.32 N m), i.e. the DCSV
        mechanism is off at this reading
      alternatives:
        # radius below |C delta'| of the runs: Omega binds (softened by its penalised slack)
        binding_0_3: ["controller.dcsv_radii=[0.3,0.3]"]
    sample_time:
      text: "not printed: the controller talked to CoppeliaSim over its remote API"
      reading: "T_s = 10 ms: controller sampled and held (zero-order hold), MPC prediction step 10 ms"
      why: >-
        chosen at the first build (NOTES.md, "Inner loop") as a typical remote-API control period; 50 ms
        (CoppeliaSim's default step) makes CASE 2's RK4 at the sample unstable (C/J_m T_s = 3.3 beyond
        RK4's 2.8), so the defensible alternative here is 20 ms
      alternatives:
        T_s_20ms: [integrator.dt=0.02, controller.sample_time=0.02]
    mpc_weights:
      text: "(17): P, Q, R 'of suitable dimensions', not printed; a small epsilon penalises vertex predictions"
      reading: "Q = diag(100 I_3 [1/m], 10 I_3 [s/m], 0.1 I_2 [1/(N m)]), R = 0.1 I_3, P = 10 Q, no epsilon"
      why: >-
        chosen at the first build (NOTES.md, "MPC"): position error weighted against its rate by the PD's
        time scale, R small enough for the MPC to act; the notes record no criterion beyond that and no
        tuning against a claim value (set in b63f102, the commit that also added the claims)
      alternatives:
        R_1: [controller.r=1.0]
        P_equals_Q: [controller.terminal=1.0]
    dls_damping:
      text: "(1) uses S_b = J_b^-1; the printed start q = 0 is an elbow and wrist singularity of the UR5"
      reading: "damped least-squares S_b = J_b^T (J_b J_b^T + lambda^2 I)^-1, lambda = 0.05"
      why: >-
        J_b^-1 does not exist at the printed start (NOTES.md, "Scene placement and path"); lambda chosen
        small against the Jacobian's singular values away from the start
      alternatives:
        lambda_0_01: [controller.damping=0.01]
        lambda_0_2: [controller.damping=0.2]
    scheduling_bounds:
      text: "(8)-(9): theta in a polytope with vertices A^[j], B^[j]; the bounds of theta are not printed"
      reading: "rho = (M_L^-1)_11 over 21 configurations of the joint segment, widened by 25 % of its range each side (used by the rho_frozen polytope only)"
      why: >-
        chosen (NOTES.md, "LPV model") so that the measured rho stays inside the polytope when the joints
        leave the straight joint-space segment (the task follows a Cartesian line)
      alternatives:
        margin_0: [controller.rho_margin=0.0]
        margin_1: [controller.rho_margin=1.0]
    scheduling_polytope:
      text: >-
        (7)-(9): A_i(theta) = sum_{j=1}^{n_theta} theta_j A_i^[j], n_theta = 6, theta measured online and its
        future values barycentric coordinates of the simplex; the vertices A^[j] and the scheduling
        functions are not printed
      reading: >-
        task simplex: 6 vertices = our error model at the configurations that put the end effector on the
        reference at t = 0, 0.4, ..., 2 s; step j (time t + j T_s) robust over the simplex edge whose nodes
        bracket t + j T_s (moving with the reference along the horizon), the position on it common to the steps
      why: >-
        criteria written before any run of it (NOTES.md, "The task simplex"): n_theta = 6 as printed,
        vertices the arm passes through on this task, theta of future steps predicted from the reference's
        time law, an LP no larger than the frozen form's (10 ms step), node times uniform (nothing tuned)
      alternatives:
        # the first pass's form: two vertices rho in [rho_min, rho_max], g and b measured and frozen
        rho_frozen: [controller.polytope=rho_frozen]
    input_bound:
      text: "(9): v_k in a polytope U, bounds not printed"
      reading: "|v|_inf <= v_max = 1 m/s^2"
      why: "chosen (NOTES.md, 'MPC'); never reached in our runs"
      alternatives:
        v_max_0_05: [controller.v_max=0.05]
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
        - {experiments: [aux16_case1, aux16_case2], paper_scale: 1.0e-6, title: "(a) aux16 (N = N_p = 2)"}
        - {experiments: [aux16N_case1, aux16N_case2], paper_scale: 1.0e-10, title: "(b) aux16N (N = 3, N_p = 5)"}
      title: "Fig. 6: ||A^T(q) q'||_inf, physical rate mismatch (solid) and the printed A(q) in floating point (dashed)"
    fig3:
      kind: stick_figures
      experiments: [aux02_case2]
      times_ms: [0.05, 175.5, 462.3, 586.7, 899.6, 1128.2]  # printed "s", read as ms (inside the 0-2 s run)
      title: "Fig. 3: aux02, CASE 2 (stick figures at the paper's snapshot times)"
    fig4:
      kind: stick_figures
      experiments: [aux16N_case1]
      times_ms: [0.05, 45.9, 154.9, 396.2, 1593.29, 1716.0]  # printed "s" ("716s" read 1716), as ms
      title: "Fig. 4: aux16N (N = 3, N_p = 5), CASE 1 (stick figures)"
    polya:
      experiments: [polya]
      title: "Theorem 1: smallest coefficient of (sum theta)^N p against the Polya degree N"
      panels:
        - {y: [min_coefficient_a], xlabel: "Polya degree N", ylabel: "min coefficient, p_a (positive on the simplex)"}
        - {y: [min_coefficient_b], xlabel: "Polya degree N", ylabel: "min coefficient, p_b (negative at the centre)"}
