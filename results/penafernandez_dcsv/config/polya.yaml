model:
  _target_: repro.models.ur5_flexible.UR5Flexible
  d:
  - 0.089159
  - 0.0
  - 0.0
  - 0.10915
  - 0.09465
  - 0.0823
  a:
  - 0.0
  - -0.425
  - -0.39225
  - 0.0
  - 0.0
  - 0.0
  alpha:
  - 1.5707963267948966
  - 0.0
  - 0.0
  - 1.5707963267948966
  - -1.5707963267948966
  - 0.0
  masses:
  - 3.7
  - 8.393
  - 2.275
  - 1.219
  - 1.219
  - 0.1879
  com:
  - - 0.0
    - -0.02561
    - 0.00193
  - - 0.2125
    - 0.0
    - 0.11336
  - - 0.15
    - 0.0
    - 0.0265
  - - 0.0
    - -0.0018
    - 0.01634
  - - 0.0
    - -0.0018
    - 0.01634
  - - 0.0
    - 0.0
    - -0.001159
  radius:
  - 0.06
  - 0.06
  - 0.06
  - 0.045
  - 0.045
  - 0.0375
  length:
  - 0.15
  - 0.425
  - 0.39225
  - 0.12
  - 0.12
  - 0.0345
  J_m: 0.1
  K: 9.025
  C: 6.65
  g: 9.81
controller:
  _target_: repro.controllers.lpv_mpc.LPVMPC
  K_p: 10.0
  K_i: 0.0
  K_d: 18.0
  damping: 0.05
  q_start:
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  q_end:
  - 0.0
  - 0.0
  - -1.5707963267948966
  - 1.5707963267948966
  - 0.0
  - 0.0
  horizon: 2
  polya_degree: 2
  sample_time: 0.01
  discretization: zoh
  q_xi:
  - 100.0
  - 100.0
  - 100.0
  q_zeta:
  - 10.0
  - 10.0
  - 10.0
  q_sigma:
  - 0.1
  - 0.1
  r: 0.1
  terminal: 10.0
  v_max: 1.0
  dcsv_radii:
  - 5.0
  - 5.0
  dcsv_weight: 100.0
  rho_margin: 0.25
  polytope: task_simplex
  n_nodes: 6
  cross_check: true
  solver: clarabel
integrator:
  _target_: repro.integrators.RK4
  dt: 0.01
  hold: true
  bound: 1000000.0
trajectory:
  _target_: repro.trajectories.line_se3.LineSE3
  start:
  - -0.4872
  - 0.5672
  - 0.1487
  end:
  - -0.4872
  - 0.256
  - 0.589
  duration: 2.0
  yaw: -1.5707963267948966
  offset:
  - -0.29575
  - -0.25005
  - 0.154191
sim:
  duration: 2.0
  t0: 0.0
  initial: desired
  q0: null
  qd0: null
  p0: null
  pd0: null
plant:
  _target_: repro.plant.PlantEffects
  noise_std: 0.0
  noise_seed: 0
  noise_dt: 0.01
  saturation: null
  coulomb: null
  friction_velocity: 0.001
overrides: []
