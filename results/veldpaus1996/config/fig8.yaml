model:
  _target_: repro.models.xy_table.XYTable
  m_s: 2.3
  m_t: 8.5
  m_e: 2.3
  l: 1.25
  d: 1.0
  r: 0.01
  J1: 0.0022
  J2: 0.000158
  k: 460.0
  w:
  - 30.0
  - 9.0
  - 20.0
  friction_smoothing: 0.05
  kinematics: rigid
  com_ratio: 1.0
controller:
  _target_: repro.controllers.crctc.DirectCRCTC
  Lambda:
  - 5.0
  - 5.0
  K_D:
  - 20.0
  - 20.0
  - 1.0
  K_P:
  - 100.0
  - 100.0
  - 1.0
  reference: periodic
  periodic_solver: nonlinear
  periodic_law: least_squares
integrator:
  _target_: repro.integrators.Euler
  dt: 0.01
  bound: 1000000.0
trajectory:
  _target_: repro.trajectories.circle.Circle
  radius: 0.1
  omega: 3.141592653589793
  center:
  - 0.0
  - 0.0
  phase: 0.0
sim:
  duration: 40.0
  t0: 0.0
  initial: given
  q0: null
  qd0: null
  p0:
  - 0.0
  - 0.0
  - 0.0
  pd0:
  - 0.0
  - 0.0
  - 0.0
plant:
  _target_: repro.plant.PlantEffects
  noise_std: 0.0
  noise_seed: 0
  noise_dt: 0.01
  saturation: null
  coulomb: null
  friction_velocity: 0.001
overrides:
- integrator=euler
- controller.reference=periodic
- sim.initial=given
- sim.p0=[0,0,0]
- sim.pd0=[0,0,0]
- sim.duration=40.0
