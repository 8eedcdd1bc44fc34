model:
  _target_: repro.models.two_flexible_link.TwoFlexibleLink
  J_h:
  - 0.1
  - 0.1
  L:
  - 0.5
  - 0.5
  rho:
  - 1.0
  - 1.0
  EI:
  - 10.0
  - 10.0
  m_link:
  - 0.5
  - 0.5
  m_h2: 0.0
  m_p: 0.1
  J_p: 0.0005
  zeta:
  - 0.01
  - 0.01
controller:
  _target_: repro.controllers.output_redefinition.OutputRedefinition
  alpha1: 0.8
  alpha2: 0.9
  K_p:
  - 100.0
  - 250.0
  K_d:
  - 100.0
  - 250.0
  coupling: hierarchical
  rates: paper
  dt_reference: 0.005
  elbow: 1
integrator:
  _target_: repro.integrators.AdaptiveRK
  dt: 0.01
  method: LSODA
  rtol: 1.0e-06
  atol: 1.0e-09
  hold: false
  bound: 100.0
trajectory:
  _target_: repro.trajectories.triangle.Triangle
  vertices:
  - - 0.3
    - 0.3
  - - 0.4
    - 0.3
  - - 0.3
    - 0.4
  period: 4.0
sim:
  duration: 4.0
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
