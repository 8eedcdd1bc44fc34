# @package _global_
# Veldpaus (1996), Direct CRCTC of a flexible TT-manipulator. Brief: ../shared/papers/veldpaus1996.md.
defaults:
  - /model: xy_table
  - /controller: crctc
  - /integrator: euler
  - /trajectory: circle

sim:
  duration: 8.0

paper:
  key: veldpaus1996
  title: Direct CRCTC of a flexible TT-manipulator
  citation: >-
    Veldpaus, B.J.A. (1996). Direct CRCTC of a flexible TT-manipulator. DCT rapporten 1996.002
    (WFW report 96.002), Eindhoven University of Technology.
  # Unprinted or ambiguous inputs (DESIGN.md, "Assumptions"; issue 14). `why` gives the printed evidence
  # and the criterion; where the criterion was written before the claims were looked at, it says so. Each
  # alternative is a list of overrides applied to every experiment; which claims flip under it is in
  # papers/veldpaus1996/NOTES.md, "Controls, kinds and assumptions".
  assumptions:
    k_units:
      text: >-
        "In all simulations, the spindle flexibility k is set to k = 0.46 [N/m]" (sec. 5.1); App. A prints
        K = k [[1,0,-1],[0,0,0],[-1,0,1]] on the belt-wheel angles (r = 0.01 m, Table 1)
      reading: >-
        0.46 N/mm between the two rims (a dropped "m" of the scan; spring torque k r^2 (phi1 - phi3)),
        model.k=460
      why: >-
        the two criteria of the brief, both physical and written before any claim was looked at (NOTES.md
        sec. 3): the spindle must be able to move the left slide against its friction w3 = 20 N (the spindle
        is the left slide's only drive), and the paper's explicit Euler at 100 Hz stays bounded over its 8 s
        and 40 s runs. Of the readings 0.46, 46, 460 and 4600 N/m only 460 meets both: at 0.46 N/m the spring
        force k d theta is ~0.2 N and the left slide's largest speed is 1.2 % of the right one's in fig3 (the
        transverse pivots about a stuck end), 13 % at 46 N/m, 86 % at 460 N/m; 4600 N/m (0.46 N m/rad,
        literally App. A's K) makes Euler unstable on a 24 rad/s mode. The first two passes used 0.46 N/m
        literally: it is the first alternative
      alternatives:
        k_printed_n_per_m: [model.k=0.46]   # "0.46 [N/m]" literally at the rims (the first passes' reading)
        k_n_per_cm: [model.k=46]     # "0.46 N/cm" (a dropped "c" of the scan)
        k_torsional: [model.k=4600]  # 0.46 N m/rad on the belt-wheel angles, literally App. A's K
    transverse_kinematics:
      text: >-
        App. A (lost in the scan) gave the Lagrangian; App. B: "p3* = (r/d)(phi1 - phi3)"; App. D's
        surviving fragments "s*" and "a11 = r[{J1/r^2 + m_s + (1/2) m_t lambda} + ... m_e s* p2* ...]"
      reading: >-
        a rigid transverse pivoted on the left slide and sliding through the right one: tan(theta) = p3*,
        the end-effector at s = d/2 + r phi2 along it (model.kinematics=rigid)
      why: >-
        NOTES.md sec. 1, before any claim was looked at: the mechanism's transverse is one rigid bar
        whose ends move independently, so its rotation and the end-effector's exact position follow from
        the geometry; App. D's s* is then sqrt(1 + p3*^2) (the end-effector's distance along the bar per
        unit of y + d/2) and a11's lambda is cos^3(theta), 1 at rest. The first pass's sheared reading
        (y = r phi2 whatever the rotation) agrees to first order in the kinematics and drops the term
        m_e s y'' theta of the equations (issue 15)
      alternatives:
        sheared: [model.kinematics=sheared]   # y = r phi2 when the transverse turns (the first pass)
    transverse_centre_of_mass:
      text: >-
        App. D: "a11 = r[{J1/r^2 + m_s + (1/2) m_t lambda} + ...]" and "g33 = D r[{m_s + m_t - 1/2 m_t
        lambda + ...} ...]"; lambda is not defined in what the scan kept; Table 1: l = 1.25 m, d = 1 m
      reading: >-
        lambda = 1, the transverse's centre of mass midway between the slideways (model.com_ratio=1)
      why: >-
        NOTES.md sec. 1, before the claims: with the centre of mass at lambda d/2 from the left end the
        model's A = M Psi has exactly the two printed groups, the right end's share 1/2 m_t lambda in a11
        and the left end's m_t - 1/2 m_t lambda in a31 (tested); a uniform bar centred between the
        slideways gives lambda = 1. The bar is 0.25 m longer than d: the alternatives put all the overhang
        on one side (centre of mass 0.375 or 0.625 m from the left end)
      alternatives:
        overhang_left: [model.com_ratio=0.75]
        overhang_right: [model.com_ratio=1.25]
    friction_units:
      text: >-
        Table 1: "w1 = 30, w2 = 9, w3 = 20 [Nm]" (the Coulomb friction of the three coordinates)
      reading: >-
        rim forces in N: friction torques r w_i sign(r phi_i'), model.w=[30,9,20]
      why: >-
        NOTES.md sec. 3, before the claims: the unit "[Nm]" does not fit 1 cm belt wheels literally (30 N m
        on a 1 cm wheel is 3000 N at the rim); the literal reading also makes the left slide's friction
        slope r^2 w3 / v_s about 1.7e4 1/s, far past explicit Euler's 2/dt = 200 1/s, so the paper's Euler
        runs could not stay bounded: it is not declared as an alternative
      alternatives:
        w_newton_millimetre: ["model.w=[3,0.9,2]"]   # "[Nmm]" torques: 30 N mm = 3 N at the rim
    friction_smoothing:
      text: >-
        eq. (1): "w is the column with friction" (Coulomb: sign of the velocity); nothing on how sign() is
        integrated; sec. 5.4 blames its RK result on "numerical problems"
      reading: >-
        sign(v) -> tanh(v / 0.05 m/s), model.friction_smoothing=0.05
      why: >-
        NOTES.md sec. 3, a numerical criterion written before the claims: the smallest round v_s for which
        neither the adaptive RK's steps collapse at velocity reversals nor explicit Euler chatters on the
        unactuated left slide (slope r^2 w3 / v_s below 2/dt). Exact sign() (model.friction_smoothing=0)
        is the paper's model but did not finish fig5 (RK) within 5 minutes here, so it is not declared
      alternatives:
        sharper_0p01: [model.friction_smoothing=0.01]   # five times sharper: Euler chatters on the left slide
    gains:
      text: >-
        the gains Lambda, K_D*, K_P* of eqs. (5) are not printed (the scan lost them); "the system input
        remains very small, so ... it seems to be possible to improve tracking by tuning" (sec. 5.2)
      reading: >-
        Lambda = diag(5, 5) 1/s, K_D* = diag(20, 20, 1), K_P* = diag(100, 100, 1) (conf/controller/crctc.yaml)
      why: >-
        NOTES.md sec. 4, not tuned to any figure: per-axis error time constants between 0.1 and 1 s, slow
        against 100 Hz sampling and comparable to the 2 s period; small positive flexible gains
      alternatives:
        kp_x3: ["controller.K_P=[300,300,1]"]
        lambda_x2: ["controller.Lambda=[10,10]"]
    initial_error_start:
      text: >-
        fig8 (sec. 8.5): "the end-effector starts in the origin with velocity zero"; figs 4 and 6 (secs.
        5.3, 5.5) print only that "an initial tracking error is present"
      reading: >-
        figs 4 and 6 start like fig8: at the origin at rest, theta = 0 (sim.p0=[0,0,0], sim.pd0=[0,0,0])
      why: >-
        the only start the text prints, and the one that makes fig4's path pass (-0.1, 0) from inside
        the circle; chosen before the claims (NOTES.md sec. 8)
      alternatives:
        # at rest on the circle's start point (a velocity error only). One override set applies to every
        # experiment, so this also moves fig8's start (printed) and fig4_kp_x10's: read its fig8 rows so.
        at_rest_on_circle: ["sim.p0=[0.1,0,0]"]
    periodic_solver:
      text: >-
        sec. 8.2: the periodic two-point boundary-value problem solved with the transition matrix (eqs.
        15-17, linear); sec. 8.7: "the reference trajectory p_d is determined from equation (21)" (the
        non-linear perfect-tracking equation)
      reading: >-
        the periodic orbit of the non-linear eq. (21) by Newton shooting, started from the linear solution
        (17) (controller.periodic_solver=nonlinear)
      why: >-
        NOTES.md sec. 6, before the claims: sec. 8.7's sentence, and the linear solution's amplitude
        (0.52 rad in theta) lies far outside the small-deformation range its linearisation assumes.
        Sec. 8.2's method is the linear one, so the paper's own computation may be the alternative
      alternatives:
        linear_bvp: [controller.periodic_solver=linear]
  experiments:
    fig3:
      description: Euler at 100 Hz, no initial tracking error (sec. 5.2)
      overrides: [integrator=euler, sim.initial=desired]
    fig4:
      description: Euler at 100 Hz, starting at the origin at rest (sec. 5.3)
      overrides: [integrator=euler, sim.initial=given, "sim.p0=[0,0,0]", "sim.pd0=[0,0,0]"]
    fig5:
      description: adaptive Runge-Kutta per 10 ms interval, no initial tracking error (sec. 5.4)
      overrides: [integrator=rk45, sim.initial=desired]
    fig6:
      description: adaptive Runge-Kutta per 10 ms interval, starting at the origin at rest (sec. 5.5)
      overrides: [integrator=rk45, sim.initial=given, "sim.p0=[0,0,0]", "sim.pd0=[0,0,0]"]
    floquet:
      kind: reference_floquet
      description: >-
        monodromy of the reference equation linearised along the desired circle without friction, as
        eq. (12) is printed (secs. 6-7)
    floquet_simulated:
      kind: simulated_floquet
      description: >-
        monodromy of the reference equation that is simulated: eq. (21) with the smoothed friction,
        linearised about rho = 0 along the desired circle (secs. 6-7, NOTES.md sec. 5)
    fig7:
      description: off-line periodic reference (two-point BVP, sec. 8.2), Runge-Kutta, no initial error
      overrides: [integrator=rk45, controller.reference=periodic, sim.initial=desired, sim.duration=20.0]
    fig8:
      description: off-line periodic reference, Euler, starting at the origin at rest (sec. 8.5)
      overrides: [integrator=euler, controller.reference=periodic, sim.initial=given, "sim.p0=[0,0,0]",
                  "sim.pd0=[0,0,0]", sim.duration=40.0]
    fig7_projected:
      description: >-
        fig7 with the alternative law of sec. 8.7, eq. (25): the control law (8) with the off-line
        periodic reference, the flexible acceleration from the unactuated row (error equation 26)
      overrides: [integrator=rk45, controller.reference=periodic, controller.periodic_law=projected,
                  sim.initial=desired, sim.duration=20.0]
    fig4_kp_x10:
      description: >-
        fig4 with the proportional gains raised tenfold (secs. 5.3, 5.6: "instability occurring when the
        proportional controller parameters are increased")
      overrides: [integrator=euler, sim.initial=given, "sim.p0=[0,0,0]", "sim.pd0=[0,0,0]",
                  "controller.K_P=[1000,1000,1]"]

  # Figures as the report draws them: four panels (x and y against time, the tracking errors, the
  # inputs, the X-Y path). Axis limits are the printed ones where the scan kept them (NOTES.md lists the
  # reading); a caption note is added when our data leave them.
  figures:
    fig3:
      experiments: [fig3]
      title: "Fig. 3: Euler integration, no initial tracking error"
      panels:
        - {y: [x, y], ref: [x_d, y_d], ylabel: "Position [m]"}
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "Tracking error [mm]", paper_ylim: [-10.0, 5.0]}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-0.5, 0.5]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]",
           paper_xlim: [-0.2, 0.2], paper_ylim: [-0.15, 0.1]}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    fig4:
      experiments: [fig4]
      title: "Fig. 4: Euler integration, initial tracking error (start at the origin at rest)"
      panels:
        - {y: [x, y], ref: [x_d, y_d], ylabel: "Position [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-2.0, 2.0]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]",
           paper_xlim: [-0.2, 0.2]}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    fig5:
      experiments: [fig5]
      title: "Fig. 5: adaptive Runge-Kutta, no initial tracking error"
      panels:
        - {y: [x, y], ref: [x_d, y_d], ylabel: "Position [m]"}
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "Tracking error [mm]"}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-40.0, 40.0]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]",
           paper_xlim: [-0.2, 0.2], paper_ylim: [-0.15, 0.1]}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    fig6:
      experiments: [fig6]
      title: "Fig. 6: adaptive Runge-Kutta, initial tracking error (start at the origin at rest)"
      panels:
        - {y: [x, y], ref: [x_d, y_d], ylabel: "Position [m]"}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]", paper_ylim: [-0.5, 0.5]}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-50.0, 50.0]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]"}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    floquet:
      experiments: [floquet]
      kind: floquet
      title: "Floquet multipliers of the linearised reference equation (eq. 14) without friction, T = 2 s"
    floquet_simulated:
      experiments: [floquet_simulated]
      kind: floquet
      title: "Floquet multipliers of the simulated reference equation (eq. 21, smoothed friction), T = 2 s"
    fig7:
      experiments: [fig7]
      title: "Fig. 7: off-line periodic reference (two-point BVP), Runge-Kutta, no initial error"
      panels:
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "Tracking error [mm]", paper_ylim: [-2.0, 6.0]}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-0.4, 0.2]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]",
           paper_xlim: [-0.2, 0.1], paper_ylim: [-0.2, 0.2]}
        - {y: [residual], ylabel: "Residual of eq. (24) [N m]"}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    fig8:
      experiments: [fig8]
      title: "Fig. 8: off-line periodic reference, Euler, start at the origin at rest"
      panels:
        - {y: [x, y], ref: [x_d, y_d], ylabel: "Position [m]", paper_ylim: [-3.0, 4.0]}
        - {y: [e_x, e_y], ylabel: "Tracking error [m]"}
        - {y: [u1, u2], ylabel: "Input [N m]", paper_ylim: [-0.2, 0.2]}
        - {kind: xy, x: x, y: y, ref: [x_d, y_d], xlabel: "X-coordinate [m]", ylabel: "Y-coordinate [m]",
           paper_xlim: [-2.0, 4.0], paper_ylim: [-0.3, 0.2]}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
    fig7_projected:
      experiments: [fig7_projected]
      title: "Sec. 8.7, eq. (25): off-line periodic reference with the control law (8), Runge-Kutta"
      panels:
        - {y: [e_x, e_y], scale: 1000.0, ylabel: "Tracking error [mm]"}
        - {y: [u1, u2], ylabel: "Input [N m]"}
        - {y: [residual], ylabel: "A33 (rho_d'' - rho'' of eq. 9) [N m], eq. (26)"}
        - {y: [theta], ylabel: "Deformation theta [rad]"}
