model:
  _target_: repro.models.rt_robot.RTRobot
  p1: 3.0
  p2: 3.0
  p3: 15.0
  p4: 5.0
  b_s: 1.0
  b_e: 1.0
  b_u: 1.0
  l: 2.0
  k: 10.0
controller:
  _target_: repro.controllers.ctcrc.AdaptiveCTCRC
  Lambda:
  - 40.0
  - 40.0
  K_r:
  - 20.0
  - 20.0
  - 20.0
  Gamma:
  - 10.0
  - 10.0
  - 10.0
  - 10.0
  p0:
  - 0.0
  - 0.0
  - 0.0
  - 0.0
  adaptation: direct
  lambda_schedule: constant
  Lambda_max:
  - 20.0
  - 20.0
  t_max: 10.0
  derivatives: analytical
  a_weak: 100.0
  numerical_method: lagrange
  a_filter: 100.0
  elastic_reference: integral
  passes: 3
integrator:
  _target_: repro.integrators.AdaptiveRK
  dt: 0.02
  method: RK45
  rtol: 0.0001
  atol: 1.0e-06
  hold: false
  bound: 1000000.0
trajectory:
  _target_: repro.trajectories.sinusoid.Sinusoid
  A_s: 0.5
  w_s: 0.7
  offset_s: 1.0
  A_e: 0.5
  w_e: 0.7
  offset_e: 0.0
sim:
  duration: 50.0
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
overrides:
- integrator.hold=false
- integrator.dt=0.02
- integrator.rtol=1.0e-4
- integrator.atol=1.0e-6
- sim.initial=desired
- sim.duration=50.0
