# Shear-driven cavity, 2D (Liu & Liu 2003, section 4.3; seed figure S.5), Re = 1, with the seed's
# walls: 40 x 40 fluid particles at cell centres (dx = 2.5e-5 m, m = rho dx^2), 320 virtual particles
# at dx/2 on the walls (81 top moving with the lid, 81 bottom, 79 left, 79 right; mass rho dx^2),
# lid U = 1e-3 m/s, mu = 1e-3 Pa s, rho = 1000 kg/m^2, c = 0.01 m/s, Wendland C2 with h = dx,
# XSPH epsilon = 0.3, Lennard-Jones D = 0.01, n1 = 12, n2 = 4, r0 = dx/2 (the book's code),
# constant dt = 5e-5 s. Strain-rate laminar viscosity (Liu & Liu 2003, section 4.2; Flebbe et al. 1994).
# The options are those of cases/cavity_seed_morris.yaml, which work best with these walls for both
# viscosity forms (measured against sph.cavity_reference):
#  * summation density over fluid and virtual particles (continuity density piles the fluid up at the
#    lid corners without bound: the fixed lid line ends there, rho reaches 3000-5000 in 1 s);
#  * p = c^2 (rho - rho0) (tait, gamma = 1) with rho0 = the summation density of the initial lattice
#    (1.0376 rho for h = dx): p = c^2 rho, the book's form, locks the top fluid rows into the lid and
#    the centre line is off by 0.14-0.18 U;
#  * virtual-particle pressure extrapolated from the fluid (Adami et al. 2012, eq. 27);
#  * particle shifting (Lind et al. 2012; Skillen et al. 2013, A = 10) against the degradation of the
#    particle distribution on closed streamlines.
# The full-mass line on the wall raises the density of the first fluid row (by ~80 % at t = 0), so the
# fluid settles ~0.03 L off the walls; a lighter line (0.14 rho dx^2 would give the right density)
# lets the Lennard-Jones force catch the first row and stops the run at its stability limit.
# Measured (1 rank, 3 s in 130 s, snapshots every 0.1 s): from t = 0.5 s on the centre line deviates
# by up to 0.104 U (median 0.061 U) at y = 0.05..0.95 L and by 0.16-0.26 U at the top fluid row (the
# strain-rate form, a first derivative of a first derivative, does not damp particle-scale velocity
# noise, which is largest under the lid); vortex centre within 0.076 L (median 0.031 L). The target is
# NOT met (1 of 26 snapshots); the Morris form (cases/cavity_seed_morris.yaml) does better.
scene: cavity_seed_strain_rate
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
materials:
  - name: water
    rest_density: 1037.6      # kg/m^2: summation density of the initial lattice (h = dx), p(t = 0) = 0
    viscosity: 1.0e-3         # Pa s
    eos: {type: tait, sound_speed: 0.01, gamma: 1.0}   # p = c^2 (rho - rho0), c in m/s
initial_conditions:
  builder: lattices
  lattices:
    # fluid at cell centres, dx = 2.5e-5 m, m = rho dx^2
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
  boundaries:
    # virtual particles at dx/2 on the walls: 81 top (moving lid), 81 bottom, 79 left, 79 right
    - {material: water, from: [0.0, 1.0e-3], to: [1.0e-3, 1.0e-3], count: 81, velocity: [1.0e-3, 0.0], mass: 6.25e-7}
    - {material: water, from: [0.0, 0.0], to: [1.0e-3, 0.0], count: 81, mass: 6.25e-7}
    - {material: water, from: [0.0, 1.25e-5], to: [0.0, 9.875e-4], count: 79, mass: 6.25e-7}
    - {material: water, from: [1.0e-3, 1.25e-5], to: [1.0e-3, 9.875e-4], count: 79, mass: 6.25e-7}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 2.5e-5}
physics:
  summation_density: {}                                  # virtual particles take the extrapolated state
  equation_of_state: {boundary_pressure: extrapolated}   # Adami et al. 2012, eqs. 27-28
  pressure_gradient: {}
  laminar_viscosity: {formulation: strain_rate}          # virtual particles on the wall: their own velocity
  xsph: {epsilon: 0.3, shifting: 10.0}
  boundary_force: {D: 0.01, r0: 1.25e-5, n1: 12, n2: 4}
time:
  mode: fixed
  dt: 5.0e-5
  end: 3.0
  progress_every: 2000
  # statistically steady: window means over 0.5 s (sampled every 100 steps) change by less than
  # 2.5 % (the strain-rate form's particle noise keeps it above that)
  steady_state: {tolerance: 0.025, every_steps: 10000, cells: 8, sample_every: 100}
output: {directory: output/cavity_seed_strain_rate, every_time: 0.1}
decomposition: {type: slab, axis: 0}
