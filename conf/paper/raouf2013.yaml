# @package _global_
# Raouf, Mohamad, Maarouf (2013), two-flexible-link arm, output redefinition. Brief:
# ../shared/papers/raouf2013.md; choices and derivations: papers/raouf2013/NOTES.md.
defaults:
  - /model: two_flexible_link
  - /controller: output_redefinition
  - /trajectory: triangle
  - /integrator: lsoda

# The paper's hierarchical laws make the closed loop stiff (a fast real mode near -1.9e4 1/s): an
# implicit/switching solver with a continuous controller (NOTES.md, "Integration").
integrator:
  dt: 0.01          # [s] reporting interval
  rtol: 1.0e-6
  atol: 1.0e-9
  bound: 100.0      # a state beyond 100 (rad, rad/s, modal units) is diverged

sim:
  duration: 4.0     # one lap of the triangle (figs. 5, 8-11 span 0-4 s)
  initial: desired

paper:
  key: raouf2013
  title: Workspace trajectory tracking control for two-flexible-link manipulator through output redefinition
  citation: >-
    Raouf, F., Mohamad, S. and Maarouf, S. (2013). Workspace trajectory tracking control for
    two-flexible-link manipulator through output redefinition. Int. J. Modelling, Identification and
    Control 18(2), 119-135.
  # Inputs the results depend on that the text does not print, or prints ambiguously (issue 14). Line
  # numbers are those of ../shared/seeds/raouf2013.txt. Per alternative, the claims whose status flips:
  # papers/raouf2013/NOTES.md, "Controls, kinds and assumptions".
  assumptions:
    triangle_vertices:
      text: >-
        sec. 5, l. 1157: "The workspace desired trajectory in triangular form is shown by Figure 5"; fig. 5a
        (l. 1163-1207): axes Xd, Yd 0.3..0.4 m, the curve itself lost in the scan; no vertices printed
      reading: "right triangle A = (0.3, 0.3) -> B = (0.4, 0.3) -> C = (0.3, 0.4) -> A, starting at A"
      why: >-
        chosen by an earlier pass to fit fig. 5a's axes and fig. 9a-b's Q1, Q2 axes (with the elbow branch
        Q2 > 0 that fig. 9b's 2..2.3 rad implies): tuned against the Q / q_r range claims, which are
        therefore kind check. The alternatives are the other right triangle in the same square (it reaches
        Q2 = 1.94 rad, outside fig. 9b), the same triangle traced the other way, and started at another
        vertex (the stability analysis is evaluated at the first vertex, a choice the text does not make)
      alternatives:
        other_right_triangle: ["trajectory.vertices=[[0.4,0.3],[0.4,0.4],[0.3,0.4]]"]
        start_at_B: ["trajectory.vertices=[[0.4,0.3],[0.3,0.4],[0.3,0.3]]"]
        reversed: ["trajectory.vertices=[[0.3,0.3],[0.3,0.4],[0.4,0.3]]"]
    timing_law:
      text: >-
        fig. 5b (l. 1163-1207): x_d(t), y_d(t) against "time (s)" 0..4, values 0.3..0.4 m; fig. 9c-f
        (l. 1323-1410): dQ1, dQ2 axes -2..2 rad/s, ddQ1 -4..2 and ddQ2 -4..4 rad/s^2; no timing law printed
      reading: "one lap in 4 s, a third of it per edge, 9th-degree rest-to-rest law on each edge (trajectory.period=4)"
      why: >-
        chosen by an earlier pass from fig. 5b's 0..4 s axis and smoothness (rest at every vertex keeps
        Q'' continuous, which the quasi-static q_fd follows), not tuned against a claim. Its peak |Q'| =
        0.54 rad/s and |Q''| = 1.56 rad/s^2 sit 2-4 times below fig. 9's axes; if those axes are
        auto-scaled (ticks every 1 and 2), the paper's peaks lie in (1, 2] and (2, 4]. A time scale T of
        this law gives |Q'| = 0.54 (4/T), |Q''| = 1.56 (4/T)^2: the velocity axes need T in [1.1, 2.1),
        the acceleration axes T in [2.5, 3.5), so no single T fits both. Alternatives written from these
        axes before running them: T = 2 (two laps in fig. 5b's 4 s, fits the velocity axes) and T = 3
        (fits the acceleration axes). Read instead as bounds only (peaks within +-2 and +-4, not above
        half of them), the fastest time scale inside both axes is T = 4 sqrt(1.56/4) = 2.5 s (|Q'| = 0.86,
        |Q''| = 3.99; issue 17, written from the axes before running it)
      alternatives:
        two_laps_in_4s: [trajectory.period=2.0]
        period_3s: [trajectory.period=3.0]
        period_2p5s: [trajectory.period=2.5]
    gains:
      text: 'sec. 5, l. 1143-1145: "The controller''s parameters are chosen by using a trial and error method as follow: K_p1 = K_d1 = K_p2 = K_d2 ... 100 and 250" (scan: "1 1 2 2100 and 250.p d p dK K K K= = = =")'
      reading: "K_p1 = K_d1 = 100, K_p2 = K_d2 = 250 (the brief's reading)"
      why: >-
        the printed order pairs (K_p1, K_d1) with the first number and (K_p2, K_d2) with the second; chosen
        before the claims were evaluated (the brief). Alternatives: one number per gain type for both links,
        and the pairs swapped
      alternatives:
        kp100_kd250: ["controller.K_p=[100.0,100.0]", "controller.K_d=[250.0,250.0]"]
        swapped: ["controller.K_p=[250.0,100.0]", "controller.K_d=[250.0,100.0]"]
    modal_damping:
      text: 'model (3) carries "D q''" (App. B) but no damping value is printed; the quasi-static equations (19)-(20), l. 531-535, have none'
      reading: "modal damping zeta = 0.01 on both modes (D_f = 2 zeta omega m_i)"
      why: >-
        a light structural damping typical of thin links, chosen before the claims were evaluated; the
        critical weights do not depend on it (the sign change is at m~ = 0), the errors do. Alternatives:
        five times more and ten times less
      alternatives:
        zeta_5pc: ["model.zeta=[0.05,0.05]"]
        zeta_0p1pc: ["model.zeta=[0.001,0.001]"]
    motor2_mass:
      text: 'sec. 2, l. 51: "It consists of two motors, two flexible links, and a payload ... The payload has a mass mp"; Table 1 (l. 1147-1155) gives hub inertias J_hi but no motor mass'
      reading: "m_h2 = 0: no lumped mass of motor 2 at the tip of link 1 (its rotor inertia J_h2 = 0.1 is carried)"
      why: >-
        the text lists no motor mass; chosen before the claims were evaluated. Alternatives: a motor as heavy
        as the payload (0.1 kg) and as a link (0.5 kg)
      alternatives:
        m_h2_0p1: [model.m_h2=0.1]
        m_h2_0p5: [model.m_h2=0.5]
    reference_rates:
      text: 'eq. (18), l. 521-529 (scrambled: "q Q q q Q ... (18)"), and l. 255: the quasi-static approach "neglects the velocity and acceleration of the flexible coordinates"'
      reading: "q_rd' = Q_d', q_rd'' = Q_d'', q_fd' = q_fd'' = 0 in the laws (controller.rates=paper)"
      why: >-
        the scan of (18) keeps q_rd = Q_d - beta q_fd and a second equality q_rd' = Q_d' (read with l. 255);
        chosen before the claims were evaluated. Alternative: the rates of the spline of q_fd (consistent)
      alternatives:
        consistent: [controller.rates=consistent]
    integrator:
      text: "sec. 5 names no integrator, step or tolerance"
      reading: "LSODA (stiffness switching), rtol 1e-6, atol 1e-9, samples every 10 ms"
      why: >-
        the hierarchical laws make the loop stiff (a pole near -1.9e4 1/s), so an implicit/switching
        solver; chosen before the claims were evaluated (Radau is already a check, solver_independent).
        Alternative: BDF at the same tolerances
      alternatives:
        bdf: [integrator.method=BDF]
  experiments:
    fig8:
      description: hierarchical laws (26), (35), alpha = (0.8, 0.9), triangle from rest on the desired motion
    exact:
      description: the same with the exact MIMO linearisation of both outputs (comparison)
      overrides: [controller.coupling=exact]
    radau:
      description: fig8 integrated with Radau IIA instead of LSODA (a second solver, a numerical check)
      overrides: [integrator.method=Radau]
    damping:
      description: the same as fig8 with 5 % modal damping instead of 1 % (effect of the chosen damping)
      overrides: ["model.zeta=[0.05,0.05]"]
    alpha2_above:
      kind: simulate_unstable
      expect: diverged
      description: alpha2 = 0.95 above the critical weight (the paper implies divergence); 0.1 ms samples
      overrides: [controller.alpha2=0.95, integrator.dt=1.0e-4, sim.duration=0.05]
    stability:
      kind: stability
      description: eigenvalues of the linear internal dynamics against alpha, critical weights (props. 3-5)
    nyquist:
      kind: nyquist_diagram
      description: Nyquist diagram of the link-2 linear part at alpha2 (fig. 6a)
    closed_loop:
      kind: closed_loop
      description: whole closed loop linearised at rest at the first vertex, against each weight (check of props. 3-5)
    floquet:
      kind: floquet
      description: "Floquet exponents of the time-varying internal dynamics A_f(t) along the periodic reference, against each weight (props. 4-5)"
    sector:
      kind: sector
      description: "the non-linearity psi of prop. 4 along the motion, its sector bound (51)-(52), small-gain test with G of fig. 6a"

    alpha2_0p91:
      kind: simulate_unstable
      description: "bracket of alpha2_c in simulation: alpha2 = 0.91 (the paper's 0.92 - 0.01), one lap; expected to track"
      overrides: [controller.alpha2=0.91]
    alpha2_0p93:
      kind: simulate_unstable
      expect: diverged
      description: "bracket of alpha2_c in simulation: alpha2 = 0.93 (the paper's 0.92 + 0.01), 0.5 s at 0.1 ms samples; expected to diverge"
      overrides: [controller.alpha2=0.93, integrator.dt=1.0e-4, sim.duration=0.5]
    alpha1_0p90:
      kind: simulate_unstable
      expect: diverged
      description: "alpha1 = 0.90 above the paper's alpha1_c = 0.85 (the paper implies divergence), one lap"
      overrides: [controller.alpha1=0.9]
    alpha1_1p03:
      kind: simulate_unstable
      description: "bracket of our closed-loop alpha1 threshold (1.041) in simulation: alpha1 = 1.03, one lap"
      overrides: [controller.alpha1=1.03]
    alpha1_1p10:
      kind: simulate_unstable
      expect: diverged
      description: "bracket of our closed-loop alpha1 threshold (1.041) in simulation: alpha1 = 1.10, one lap"
      overrides: [controller.alpha1=1.1]

  figures:
    fig5:
      experiments: [fig8]
      kind: triangle
      title: "Fig. 5: desired workspace triangle, (a) Y_d vs X_d, (b) x_d(t), y_d(t) (vertices and timing chosen)"
    fig6:
      experiments: [nyquist, stability]
      kind: nyquist_eigenvalues
      paper_alpha_c: 0.92
      paper_ylim: [0.0, 2500.0]
      title: "Fig. 6: stability of link 2, (a) Nyquist diagram, (b) eigenvalues against alpha2"
    fig7:
      experiments: [stability]
      kind: eigenvalues
      link: 1
      paper_alpha_c: 0.85
      paper_ylim: [-500.0, 2000.0]
      title: "Fig. 7: stability of link 1, eigenvalues against alpha1"
    fig8:
      experiments: [fig8]
      title: "Fig. 8: tracking of the X-Y trajectory"
      panels:
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X [m]", ylabel: "Y [m]", paper_xlim: [0.3, 0.4],
           paper_ylim: [0.3, 0.4]}
    fig9:
      experiments: [fig8]
      title: "Fig. 9: virtual coordinates (desired dashed), positions, velocities, accelerations"
      panels:
        - {y: [Q1], ref: [Q1_d], ylabel: "Q1 [rad]", paper_ylim: [-0.5, -0.1]}
        - {y: [Q2], ref: [Q2_d], ylabel: "Q2 [rad]", paper_ylim: [2.0, 2.3]}
        - {y: [Q1_dot], ref: [Q1_dot_d], ylabel: "dQ1 [rad/s]", paper_ylim: [-2.0, 2.0]}
        - {y: [Q2_dot], ref: [Q2_dot_d], ylabel: "dQ2 [rad/s]", paper_ylim: [-2.0, 2.0]}
        - {y: [Q1_ddot_d], ylabel: "ddQ1 desired [rad/s^2]", paper_ylim: [-4.0, 2.0]}
        - {y: [Q2_ddot_d], ylabel: "ddQ2 desired [rad/s^2]", paper_ylim: [-4.0, 4.0]}
    fig10:
      experiments: [fig8]
      title: "Fig. 10: joint space, (a)-(b) flexible coordinates, (c)-(d) rigid coordinates (desired dashed)"
      panels:
        - {y: [q_f1], ref: [q_f1_d], ylabel: "q_f1 [-]"}
        - {y: [q_f2], ref: [q_f2_d], ylabel: "q_f2 [-]"}
        - {y: [q_r1], ref: [q_r1_d], ylabel: "q_r1 [rad]", paper_ylim: [-0.5, -0.1]}
        - {y: [q_r2], ref: [q_r2_d], ylabel: "q_r2 [rad]", paper_ylim: [2.0, 2.3]}
    fig11:
      experiments: [fig8]
      title: "Fig. 11: errors, (a)-(b) joints, (c)-(d) flexible coordinates, (e)-(f) workspace"
      panels:
        - {y: [e_r1], ylabel: "e_r1 [rad]", paper_ylim: [-5.0e-3, 5.0e-3]}
        - {y: [e_r2], ylabel: "e_r2 [rad]", paper_ylim: [-1.0e-2, 5.0e-3]}
        - {y: [e_f1], ylabel: "e_f1 [-]"}
        - {y: [e_f2], ylabel: "e_f2 [-]"}
        - {y: [e_x], scale: 1000.0, ylabel: "e_x [mm]"}
        - {y: [e_y], scale: 1000.0, ylabel: "e_y [mm]"}
    exact:
      experiments: [exact]
      title: "Exact MIMO linearisation (comparison): joint and workspace errors"
      panels:
        - {y: [e_r1, e_r2], ylabel: "joint errors [rad]"}
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "workspace errors [mm]"}
        - {y: [e_y1, e_y2], ylabel: "output errors y_d - y [rad]"}
        - {y: [u1, u2], ylabel: "torques [N m]"}
    damping:
      experiments: [damping]
      title: "Effect of the chosen modal damping: zeta = 0.05 instead of 0.01"
      panels:
        - {y: [e_r1, e_r2], ylabel: "joint errors [rad]"}
        - {y: [e_f1, e_f2], ylabel: "flexible errors [-]"}
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "workspace errors [mm]"}
        - {y: [u1, u2], ylabel: "torques [N m]"}
    closed_loop:
      experiments: [closed_loop]
      kind: closed_loop_figure
      title: "Closed-loop check of the critical weights: the whole 8-state loop linearised at rest"
    floquet:
      experiments: [floquet]
      kind: floquet_figure
      title: "Time-varying internal dynamics A_f(t) along the periodic triangle: Floquet against frozen time"
    sector:
      experiments: [sector]
      kind: sector_figure
      title: "Prop. 4: psi of (47)-(52) along the motion, harmonic coefficients and sector gain k"
    alpha2_above:
      experiments: [alpha2_above]
      title: "alpha2 = 0.95 > alpha2_c: the loop diverges within 2 ms (time in s)"
      panels:
        - {y: [q_f2], ref: [q_f2_d], ylabel: "q_f2 [-]"}
        - {y: [q_f1], ref: [q_f1_d], ylabel: "q_f1 [-]"}
        - {y: [e_r1, e_r2], ylabel: "joint errors [rad]"}
        - {y: [u1, u2], ylabel: "torques [N m]"}
