# @package _global_
# fat2010: FAT-based adaptive control of a flexible-joint 2-link arm. Brief: ../shared/papers/fat2010.md.
defaults:
  - /model: planar2_flexible_joint
  - /controller: fat
  - /integrator: rk45
  - /trajectory: circle_fat2010

sim:
  duration: 10.0
  initial: given
  q0: [-0.184, 1.94, -0.184, 1.94]   # q(0) = theta(0) (sec. 3), at rest
  qd0: [0.0, 0.0, 0.0, 0.0]

paper:
  key: fat2010
  title: FAT-based adaptive control of flexible-joint robots with time-varying uncertainties
  citation: >-
    (Authors not in the text.) FAT-based adaptive controller for flexible-joint robots with time-varying
    uncertainties. In: Advances in Robot Manipulators, InTech, 2010, ch. 2.
  assumptions:
    K_d:
      text: >-
        sec. 3 (seed l. 446): "The controller gains are selected as (0.1,0.1)d diagK" (K_d = diag(0.1, 0.1));
        after (14) (l. 253): "where 1 / 4d n nK I", read K_d > (1/4) I, the chapter's own condition, which the
        printed 0.1 violates
      reading: >-
        the printed K_d = diag(0.1, 0.1) in the printed-gain runs (adaptive_printed_kd, tau_r0_printed_gains);
        K_d = diag(5, 5) in the run of record of figs. 2-8 (adaptive) and the known-robot runs: a deviation
      why: >-
        not chosen before the claims: 5 was adopted after the printed 0.1 failed the 1 cm / 3 s readings of
        figs. 2-3 (NOTES.md secs. 5-6), so the adaptive run's tracking claims are checks and the printed gain
        carries the reproduction claims. K_d > I/4 says the chapter's analysis needs more than 0.1
      alternatives:
        printed_everywhere: ["controller.K_d=[0.1,0.1]"]
        just_above_quarter: ["controller.K_d=[0.3,0.3]"]
    tau_d_rates:
      text: >-
        sec. 2.B: the control (16) carries tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''), whose rates need
        q'' and q'''; the text says "q'' is not easy to measure" and (abstract) "the joint acceleration is not
        needed in the controller realization", but not how tau_d', tau_d'' are obtained
      reading: >-
        estimated: q'', q''' from eq. (3) with D^, C^, g^ and the measured tau, tau' (derivative_source=estimated,
        realisable: no acceleration measured)
      why: >-
        written before the claims (NOTES.md sec. 2a): the only realisable source among those the text allows;
        the exact plant rates are an oracle a controller with unknown D, C, g cannot use. It caps gamma_g: the
        estimated rates stall for gamma_g >= 700 (issue 18), so the plant alternative is also run with a
        larger gamma_g (2000, picked after 1000 settled at 4.6 s: that alternative is tuned)
      alternatives:
        plant: [controller.derivative_source=plant]
        plant_gamma_g_2000: [controller.derivative_source=plant, controller.gamma_g=2000.0]
    reference_model:
      text: >-
        (7) J_r tau_r'' + B_r tau_r' + K_r tau_r = J_r tau_d'' + B_r tau_d' + K_r tau_d, then (8)-(9), (10),
        (16), (17) with "ττ dd" (tau_dd), garbled in the scan (seed ll. 194-277)
      reading: the full model (reference_model=full), tau_dd with both rate terms
      why: >-
        written before the claims: every equation after (7) carries tau_dd, and only the full model makes
        tau_r - tau_d obey the homogeneous equation the proof of (26) needs (NOTES.md sec. 2a)
      alternatives:
        reduced: [controller.reference_model=reduced]
    reference_model_bandwidth:
      text: "J_r, B_r, K_r of (7) are not printed"
      reading: J_r = I, B_r = 2 zeta_r omega_r I, K_r = omega_r^2 I, zeta_r = 1, omega_r = 150 rad/s
      why: >-
        chosen from a stability criterion before the claims (NOTES.md sec. 2: the uncompensated B q' part of h
        closes a loop unstable below about 100 rad/s); 100 and 125 rad/s stall, 300 is the next value that runs
      alternatives:
        omega_r_300: [controller.omega_r=300.0]
    fourier_period:
      text: >-
        sec. 3: "Each element of D, C, g and h is approximated by the first 41 terms of the Fourier series";
        the base period is not printed
      reading: T = 100 s (10 x the run), 41 terms
      why: >-
        chosen with the gains (NOTES.md sec. 5: the integrator gain gamma n/T limits gamma_g), not before the
        claims; T = 10 s (the circle's period) is the natural reading, run with gamma_g scaled to the same
        high-frequency gain gamma n/T
      alternatives:
        period_50: [controller.period=50.0]
        period_10_same_high_frequency_gain: [controller.period=10.0, controller.gamma_g=50.0]
    adaptation_gains:
      text: '"All we have to do is to pick some controller parameters" (sec. 3): gamma_D, gamma_C, gamma_g not printed'
      reading: gamma_D = gamma_C = 0.1, gamma_g = 500
      why: >-
        tuned: gamma_g = 500 was picked from 22 runs against the 1 cm / 3 s readings of figs. 2-3 (NOTES.md
        sec. 6); those claims are checks
      alternatives:
        gamma_g_300: [controller.gamma_g=300.0]
        gamma_DC_0.03: [controller.gamma_D=0.03, controller.gamma_C=0.03]
    gamma_h:
      text: "Q_h of (23)-(25) is not printed; fig. 8 (h^ against h) is lost in the scan"
      reading: gamma_h = 1e-4
      why: >-
        chosen before the fig. 8 claim, from the size of b = B_p^T P e_m (about 1e4 times s, NOTES.md sec. 4);
        with it h^ stays within 0.02 N m of zero: the h approximation is effectively off
      alternatives:
        gamma_h_1e-2: [controller.gamma_h=0.01]
        gamma_h_10: [controller.gamma_h=10.0]
    initial_weights:
      text: >-
        sec. 3: "pick some initial weighting matrices" (not printed); tau_r(0) = tau_d(0) = [-0.39, 0.72] is
        printed, and fig. 5's D22 axis is 0.09..0.12
      reading: D^(0) = diag(0.5, 0.1) through the constant basis function, all other weights zero
      why: >-
        a rough guess of the diagonal of D (D11(q0) = 0.46, D22 = 0.117), chosen with the gains, not before the
        claims; D^22(0) = 0.1 was read from fig. 5's D22 axis, the axis fig5_D_within_axes reads. The printed evidence pulls two ways: tau_r(0) needs D^(0) = 0 (D^22(0) = 0.1 moves tau_r2(0)
        by -0.18 N m), the D22 axis needs D^22 near 0.1 from the start
      alternatives:
        true_diagonal_at_q0: ["controller.D0=[0.461,0.1173]"]
        zero_with_plant_rates: ["controller.D0=[0.0,0.0]", controller.derivative_source=plant]
    circle_start:
      text: >-
        sec. 3: "track a 0.2m-radius circle centered at (0.8 m, 1.0 m) in 10 seconds": start point and
        direction not printed
      reading: counter-clockwise from (1.0, 1.0) m (phase 0)
      why: >-
        phase 0 was chosen in the first delivery before any claim (the simplest reading); the printed tau_r(0)
        can fix the phase (0.228 rad matches both magnitudes to 0.007 N m), so that alternative is tuned
        against tau_r0_magnitude
      alternatives:
        phase_from_tau_r0: [trajectory.phase=0.228]
        nearest_to_start: [trajectory.phase=-2.034]
    sigma:
      text: "Remark 1: the sigma-modification; sigma not printed"
      reading: sigma = 1e-3
      why: chosen with the gains (NOTES.md sec. 6), not before the claims
      alternatives:
        sigma_1e-2: [controller.sigma=0.01]
    q_m:
      text: "Q_m of A_m^T P + P A_m = -Q_m (23) is not printed"
      reading: Q_m = I (q_m = 1)
      why: >-
        chosen before the claims as the identity; q_m only scales P, hence b = B_p^T P e_m and the h update;
        6 is the value of the dV/dt test (> 1/(2 K_d) for the printed K_d)
      alternatives:
        q_m_6: [controller.q_m=6.0]
  experiments:
    adaptive:
      description: >-
        FAT adaptive controller (sec. 2.B), 41 Fourier terms, full reference model (7) with tau_d', tau_d''
        from the estimated dynamics, from q(0) = theta(0) = [-0.184, 1.94]; gains of conf/controller/fat.yaml
        (K_d = diag(5, 5): deviation, NOTES.md sec. 5)
      overrides: [integrator=rk45, integrator.hold=false]
    adaptive_printed_kd:
      description: >-
        the same FAT controller (full reference model) with the printed K_d = diag(0.1, 0.1): it runs, but a
        lightly damped 3 Hz oscillation keeps the end point about 2 cm off the circle at 10 s
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[0.1,0.1]"]
    adaptive_printed_kd_reduced:
      description: >-
        printed K_d = diag(0.1, 0.1) with the reduced reference model (tau_dd = tau_d, a 150 rad/s lag in the
        torque loop): a sustained 3 Hz oscillation up to 0.3 m (the negative result the full model removes)
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[0.1,0.1]",
                  controller.reference_model=reduced]
    known:
      description: known-robot controller (sec. 2.A, eqs. 6-13) with the gains shared with the FAT run
      kind: simulate_known
      overrides: [integrator=rk45, integrator.hold=false]
    known_paper_gains:
      description: known-robot controller (sec. 2.A) with the printed K_d = diag(0.1, 0.1), same start
      kind: simulate_known
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[0.1,0.1]"]

    tau_r0_printed_gains:
      description: >-
        the first instant of the FAT controller as sec. 3 prints it (K_d = diag(0.1, 0.1), zero initial
        weights), for tau_r(0) = tau_d(0) = -K_d s(0): exact tau_d rates (zero weights leave D^ = 0, which the
        estimated rates cannot invert; tau_r(0) does not depend on them), 0.05 s
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[0.1,0.1]", "controller.D0=[0.0,0.0]",
                  controller.derivative_source=plant, sim.duration=0.05]

  figures:
    fig2:
      experiments: [adaptive]
      title: "Fig. 2: end-point path, actual vs desired (start at (0.6, 0.6) m)"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]"}
    fig3:
      experiments: [adaptive]
      title: "Fig. 3: joint angles, actual vs desired"
      panels:
        - {y: [q1], ref: [q1_d], ylabel: "Link 1 angle [rad]", paper_ylim: [-0.2, 0.8]}
        - {y: [q2], ref: [q2_d], ylabel: "Link 2 angle [rad]", paper_ylim: [0.0, 2.0]}
    fig4:
      experiments: [adaptive]
      title: "Fig. 4: actuator inputs"
      panels:
        - {y: [u1], ylabel: "u1 [N m]"}
        - {y: [u2], ylabel: "u2 [N m]"}
    fig5:
      experiments: [adaptive]
      title: "Fig. 5: estimates of D vs true values"
      panels:
        - {y: [D11_hat], ref: [D11], ylabel: "D11 [kg m^2]", paper_ylim: [0.0, 0.8]}
        - {y: [D12_hat], ref: [D12], ylabel: "D12 [kg m^2]", paper_ylim: [-0.1, 0.25]}
        - {y: [D21_hat], ref: [D21], ylabel: "D21 [kg m^2]", paper_ylim: [-0.05, 0.3]}
        - {y: [D22_hat], ref: [D22], ylabel: "D22 [kg m^2]", paper_ylim: [0.09, 0.12]}
    fig6:
      experiments: [adaptive]
      title: "Fig. 6: estimates of C vs true values"
      panels:
        - {y: [C11_hat], ref: [C11], ylabel: "C11 [kg m^2/s]"}
        - {y: [C12_hat], ref: [C12], ylabel: "C12 [kg m^2/s]"}
        - {y: [C21_hat], ref: [C21], ylabel: "C21 [kg m^2/s]"}
        - {y: [C22_hat], ref: [C22], ylabel: "C22 [kg m^2/s]"}
    fig7:
      experiments: [adaptive]
      title: "Fig. 7: estimates of g vs true values"
      panels:
        - {y: [g1_hat], ref: [g1], ylabel: "g1 [N m]"}
        - {y: [g2_hat], ref: [g2], ylabel: "g2 [N m]"}
    fig8:
      experiments: [adaptive]
      title: "Fig. 8: estimates of h = J q'' + B q' vs true values"
      panels:
        - {y: [h1_hat], ref: [h1], ylabel: "h1 [N m]"}
        - {y: [h2_hat], ref: [h2], ylabel: "h2 [N m]"}
    adaptive_printed_kd_xy:
      experiments: [adaptive_printed_kd]
      title: "FAT controller (full reference model) with the printed K_d = diag(0.1, 0.1): end-point path and tracking error"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
    adaptive_printed_kd_reduced_xy:
      experiments: [adaptive_printed_kd_reduced]
      title: "FAT controller, printed K_d = diag(0.1, 0.1), reduced reference model (tau_d lagged): path and error"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
    known_xy:
      experiments: [known]
      title: "Known-robot controller (sec. 2.A): end-point path and tracking error"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
    known_paper_gains_xy:
      experiments: [known_paper_gains]
      title: "Known-robot controller (sec. 2.A) with the printed K_d = diag(0.1, 0.1)"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
