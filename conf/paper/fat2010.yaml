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
