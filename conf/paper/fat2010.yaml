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
        the printed K_d = diag(0.1, 0.1) in every FAT run (figs. 2-8, the run of record `adaptive`); K_d = diag(5,
        5) only in the known-robot check `known`
      why: >-
        printed. K_d > I/4 is the sufficient condition of the chapter's proof with Q_m = I (NOTES.md sec. 2c), not
        a stability bound of the loop; the sweep sweep_kd shows what it does. The first delivery's K_d = 5 (with
        the D^-inversion rates and gamma_g = 500) was adopted after 0.1 failed the tracking readings: it is an
        alternative, not the reading
      alternatives:
        # the D^-inversion needs D^(0) > 0: the first reading's D0 (also for tau_r0_printed_gains' zero weights)
        run_of_record_kd5_estimated: ["controller.K_d=[5.0,5.0]", controller.derivative_source=estimated, controller.gamma_g=500.0, "controller.D0=[0.5,0.1]"]
        just_above_quarter: ["controller.K_d=[0.3,0.3]"]
    tau_d_rates:
      text: >-
        sec. 2.B: the control (16) carries tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''), whose rates need
        q'' and q'''; the text says "q'' is not easy to measure" and (abstract) "the joint acceleration is not
        needed in the controller realization", but not how tau_d', tau_d'' are obtained
      reading: >-
        differentiator: a third-order linear differentiator of the computed tau_d (w_f = 600 rad/s), realisable
        (tau_d is a function of the measured q, q' and the weights; NOTES.md sec. 2b)
      why: >-
        written before its runs (NOTES.md sec. 2b): the D^-inversion source (q'', q''' from eq. 3 with D^, C^, g^,
        the first reading) stalls for gamma_g >= 700 at the printed K_d; a differentiator of tau_d needs no model
        and keeps tau_r - tau_d small independently of the estimation errors. The exact plant rates are an oracle
        a controller with unknown D, C, g cannot use: an alternative only
      alternatives:
        estimated_gamma_g_500: [controller.derivative_source=estimated, controller.gamma_g=500.0, "controller.D0=[0.5,0.1]"]
        plant: [controller.derivative_source=plant]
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
        claims; T = 10 s (the circle's period) is the natural reading, run with gamma_g scaled (2000 -> 200) to the same
        high-frequency gain gamma n/T
      alternatives:
        period_50: [controller.period=50.0]
        period_10_same_high_frequency_gain: [controller.period=10.0, controller.gamma_g=200.0]
    adaptation_gains:
      text: '"All we have to do is to pick some controller parameters" (sec. 3): gamma_D, gamma_C, gamma_g not printed'
      reading: gamma_D = gamma_C = 0.1, gamma_g = 2000
      why: >-
        gamma_g by the rule of NOTES.md sec. 2b, written before the runs: the largest of {500, 1000, 2000, 4000}
        for which the 10 s run finishes with q1, q2 inside fig. 3's printed axes (4000 diverges in the first
        0.05 s); disclosed there: the first pass had seen the oracle pass at 2000. gamma_D, gamma_C as delivered
        (chosen with K_d = 5, NOTES.md sec. 6)
      alternatives:
        gamma_g_1000: [controller.gamma_g=1000.0]
        gamma_g_500: [controller.gamma_g=500.0]
        gamma_DC_0.03: [controller.gamma_D=0.03, controller.gamma_C=0.03]
    gamma_h:
      text: "Q_h of (23)-(25) is not printed; fig. 8 (h^ against h) is lost in the scan"
      reading: gamma_h = 1e-4
      why: >-
        chosen before the fig. 8 claim, from the size of b = B_p^T P e_m (about 1e4 times s, NOTES.md sec. 4);
        with it h^ stays within 0.02 N m of zero: the h approximation is effectively off (fig8_h_approximated)
      alternatives:
        gamma_h_1e-2: [controller.gamma_h=0.01]
        gamma_h_1: [controller.gamma_h=1.0]
        gamma_h_10: [controller.gamma_h=10.0]
    differentiator_bandwidth:
      text: "not printed (the differentiator is ours: the chapter does not say how tau_d', tau_d'' are obtained)"
      reading: w_f = 600 rad/s = 4 omega_r
      why: >-
        written before its runs (NOTES.md sec. 2b): faster than the 150 rad/s reference model it feeds, lag
        3/w_f = 5 ms of tau_d''
      alternatives:
        w_f_300: [controller.differentiator_bandwidth=300.0]
        w_f_1200: [controller.differentiator_bandwidth=1200.0]
    initial_weights:
      text: >-
        sec. 3: "pick some initial weighting matrices" (not printed); tau_r(0) = tau_d(0) = [-0.39, 0.72] is
        printed, and fig. 5's D22 axis is 0.09..0.12
      reading: D^(0) = diag(0.5, 0.1) through the constant basis function, all other weights zero
      why: >-
        a rough guess of the diagonal of D (D11(q0) = 0.46, D22 = 0.117), chosen with the gains, not before the
        claims; D^22(0) = 0.1 was read from fig. 5's D22 axis, the axis fig5_D_within_axes reads. The printed
        evidence pulls two ways: tau_r(0) needs D^(0) = 0 (D^22(0) = 0.1 moves tau_r2(0) by -0.18 N m; the
        tau_r(0) claims read the zero-weight experiment tau_r0_printed_gains), the D22 axis needs D^22 near 0.1
        from the start. Zero weights are realisable with the differentiator (not with the D^-inversion)
      alternatives:
        true_diagonal_at_q0: ["controller.D0=[0.461,0.1173]"]
        zero: ["controller.D0=[0.0,0.0]"]
    circle_start:
      text: >-
        sec. 3: "track a 0.2m-radius circle centered at (0.8 m, 1.0 m) in 10 seconds": start point and
        direction not printed; tau_r(0) = [-0.39, 0.72] = tau_d(0) printed
      reading: counter-clockwise from the phase 0.228 rad (the point (0.995, 1.045) m)
      why: >-
        fitted (issue 18): with the printed K_d and zero weights tau_d(0) = -K_d s(0) depends on the start point;
        the phase 0.228 rad minimises max_i ||tau_d_i(0)| - |printed_i|| (0.0071 N m, two numbers, one
        parameter; NOTES.md sec. 1), so tau_r0_magnitude is a check. The signs are not matched by any phase.
        Phase 0 was the first delivery's reading, chosen before any claim
      alternatives:
        phase_0: [trajectory.phase=0.0]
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
        FAT adaptive controller (sec. 2.B) with the printed K_d = diag(0.1, 0.1) and Lambda = diag(5, 5), 41
        Fourier terms, full reference model (7) with tau_d', tau_d'' from a differentiator of tau_d (NOTES.md
        sec. 2b), from q(0) = theta(0) = [-0.184, 1.94]; other gains of conf/controller/fat.yaml
      overrides: [integrator=rk45, integrator.hold=false]
    adaptive_estimated_rates:
      description: >-
        the first reading of the rates: q'', q''' by inverting D^ in eq. (3) (derivative_source=estimated), the
        printed K_d, gamma_g = 500 (it stalls for gamma_g >= 700): a lightly damped 3 Hz oscillation keeps the
        end point about 2 cm off the circle at 10 s
      overrides: [integrator=rk45, integrator.hold=false, controller.derivative_source=estimated,
                  controller.gamma_g=500.0]
    adaptive_printed_kd_reduced:
      description: >-
        printed K_d = diag(0.1, 0.1) with the reduced reference model (tau_dd = tau_d, a 150 rad/s lag in the
        torque loop), gamma_g = 500: a sustained 3 Hz oscillation up to 0.3 m (the negative result the full
        model removes)
      overrides: [integrator=rk45, integrator.hold=false, controller.reference_model=reduced,
                  controller.gamma_g=500.0]
    sweep_kd:
      description: >-
        the run of record with K_d = {controller.K_d} I (the chapter's K_d > I/4 after (14); the printed 0.1
        is below it)
      base: adaptive
      grid: {controller.K_d: [0.1, 0.25, 1.0, 5.0]}
      id: "sweep_kd{controller.K_d}"
    known:
      description: >-
        known-robot controller (sec. 2.A, eqs. 6-13) with K_d = diag(5, 5) (a check of our implementation; sec.
        2.A has no simulation of its own)
      kind: simulate_known
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[5.0,5.0]"]
    known_paper_gains:
      description: known-robot controller (sec. 2.A) with the printed K_d = diag(0.1, 0.1), same start
      kind: simulate_known
      overrides: [integrator=rk45, integrator.hold=false, "controller.K_d=[0.1,0.1]"]

    tau_r0_printed_gains:
      description: >-
        the first instant of the FAT controller as sec. 3 prints it (K_d = diag(0.1, 0.1), zero initial
        weights), for tau_r(0) = tau_d(0) = -K_d s(0), the rates by the differentiator (zero weights are
        realisable with it), 0.01 s: only the first instant is read (with zero weights and gamma_g = 2000 the
        loop leaves the state bound at t = 0.042 s, NOTES.md sec. 6a)
      overrides: [integrator=rk45, integrator.hold=false, "controller.D0=[0.0,0.0]", sim.duration=0.01]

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
      kind: estimates_on_own_scale
      title: "Fig. 5: estimates of D vs true values (own scale; the printed axis ranges shaded)"
      panels:
        - {y: D11_hat, ref: D11, ylabel: "D11 [kg m^2]", paper_range: [0.0, 0.8]}
        - {y: D12_hat, ref: D12, ylabel: "D12 [kg m^2]", paper_range: [-0.1, 0.25]}
        - {y: D21_hat, ref: D21, ylabel: "D21 [kg m^2]", paper_range: [-0.05, 0.3]}
        - {y: D22_hat, ref: D22, ylabel: "D22 [kg m^2]", paper_range: [0.09, 0.12]}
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
    adaptive_estimated_rates_xy:
      experiments: [adaptive_estimated_rates]
      title: "Printed K_d = diag(0.1, 0.1), tau_d rates by inverting D^ (gamma_g = 500): end-point path and tracking error"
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
    sweep_kd:
      experiments: [sweep_kd]
      kind: sweep_kd
      title: "K_d sweep (the chapter's K_d > I/4 after (14); printed 0.1): end-point error of the run of record"
