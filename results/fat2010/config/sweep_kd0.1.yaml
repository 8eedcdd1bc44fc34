model:
  _target_: repro.models.planar2_flexible_joint.Planar2FlexibleJoint
  m1: 0.5
  m2: 0.5
  l1: 0.75
  l2: 0.75
  lc1: 0.375
  lc2: 0.375
  I1: 0.09375
  I2: 0.046975
  J:
  - 0.02
  - 0.01
  B:
  - 5.0
  - 4.0
  K:
  - 100.0
  - 100.0
  g: 9.81
controller:
  _target_: repro.controllers.fat.FATAdaptive
  Lambda:
  - 5.0
  - 5.0
  K_d: 0.1
  omega_r: 150.0
  zeta_r: 1.0
  n_terms: 41
  period: 100.0
  gamma_D: 0.1
  gamma_C: 0.1
  gamma_g: 2000.0
  gamma_h: 0.0001
  sigma: 0.001
  q_m: 1.0
  D0:
  - 0.5
  - 0.1
  elbow: 1
  reference_model: full
  derivative_source: differentiator
  differentiator_bandwidth: 600.0
integrator:
  _target_: repro.integrators.AdaptiveRK
  dt: 0.01
  method: RK45
  rtol: 1.0e-06
  atol: 1.0e-09
  hold: false
  bound: 1000000.0
trajectory:
  _target_: repro.trajectories.circle.Circle
  radius: 0.2
  omega: 0.6283185307179586
  center:
  - 0.8
  - 1.0
  phase: 0.228
sim:
  duration: 10.0
  t0: 0.0
  initial: given
  q0:
  - -0.184
  - 1.94
  - -0.184
  - 1.94
  qd0:
  - 0.0
  - 0.0
  - 0.0
  - 0.0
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
overrides:
- integrator=rk45
- integrator.hold=false
- controller.K_d=0.1
