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

  figures:
    fig5:
      experiments: [fig8]
      kind: triangle
      title: "Fig. 5: desired workspace triangle, (a) Y_d vs X_d, (b) x_d(t), y_d(t) (vertices and timing chosen)"
    fig6:
      experiments: [nyquist, stability]
      kind: nyquist_eigenvalues
      paper_alpha_c: 0.92
      title: "Fig. 6: stability of link 2, (a) Nyquist diagram, (b) eigenvalues against alpha2"
    fig7:
      experiments: [stability]
      kind: eigenvalues
      link: 1
      paper_alpha_c: 0.85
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
    alpha2_above:
      experiments: [alpha2_above]
      title: "alpha2 = 0.95 > alpha2_c: the loop diverges within 2 ms (time in s)"
      panels:
        - {y: [q_f2], ref: [q_f2_d], ylabel: "q_f2 [-]"}
        - {y: [q_f1], ref: [q_f1_d], ylabel: "q_f1 [-]"}
        - {y: [e_r1, e_r2], ylabel: "joint errors [rad]"}
        - {y: [u1, u2], ylabel: "torques [N m]"}
