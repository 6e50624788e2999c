# Shear-driven cavity, 2D (Liu & Liu 2003, section 4.3; seed figure S.5), Re = 1: the improved scene,
# which meets the validation targets of sph.plot_cavity against sph.cavity_reference.
# Box L = 1e-3 m, lid U = 1e-3 m/s, mu = 1e-3 Pa s, rho = 1000 kg/m^2, 40 x 40 fluid particles at
# cell centres (dx = 2.5e-5 m, m = rho dx^2), Wendland C2, constant dt = 5e-5 s, as the seed.
# What differs from the seed (cases/cavity_seed_*.yaml), and why:
#  * walls: three rows of fixed particles at the fluid spacing behind each wall (Morris, Fox & Zhu
#    1997) instead of one line of virtual particles on the wall, so every fluid particle has a full
#    kernel support; the lid rows span the corners;
#  * generalized wall boundary conditions (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057): wall
#    pressure and density from the surrounding fluid (equation_of_state.boundary_pressure, eqs. 27-28),
#    wall velocity in the viscous sums mirrored about the wall velocity
#    (laminar_viscosity.boundary_velocity, eqs. 22-23) so the shear at the lid is not halved;
#  * no background pressure: p = c^2 (rho - rho0) (tait, gamma = 1), rho0 = the summation density of
#    the initial lattice (1.0105 rho for h = 1.3 dx), so p = 0 at t = 0; with p = c^2 rho the
#    background pressure locks the fluid rows into the wall lattice;
#  * h = 1.3 dx: smaller lattice-sum ripple (so less pressure noise) than h = dx;
#  * particle shifting (xsph.shifting; Lind et al. 2012, Skillen et al. 2013, A = 10): without it the
#    particle distribution on the closed streamlines degrades within ~0.3 s and the vortex weakens;
#  * c = 0.02 m/s (Mach 0.05) instead of 0.01: the same walls at c = 0.01 also meet the targets, but
#    the Stokes pressure ~ mu U / r at the lid corners then compresses the fluid by up to +30 / -40 %,
#    particles at the downstream corner rattle at up to 10 U and the steady-state measure below does
#    not fall under ~0.1; at c = 0.1 the pressure noise of the particle disorder freezes the flow;
#  * Lennard-Jones backstop D = 1e-5 m^2/s^2 with r0 = dx (the wall lattice spacing, so no fluid
#    particle slips between two wall particles): the book's D = 0.01 makes the corner particle rattle
#    at up to 13 U; D = 1e-5 is the weakest that kept every particle in the box over 3 s.
# Measured (2 ranks; sph.plot_cavity, window 0.75-1.5 s): stops at 1.5 s (window-mean change
# 0.019; 86 s wall); centre-line deviation from the reference interpolated like SPH <= 0.025 U (u) and
# 0.015 U (v), particles next to the centre lines <= 0.032 U off the reference at their positions,
# vortex centre within 0.033 L (time-mean field: 0.013 L); run on to 3 s the same holds (0.027 U,
# 0.016 U, centre <= 0.053 L per snapshot, 0.002 L time-mean). No particle leaves the box.
# sph.plot_cavity's 'du line' (SPH line against the reference's own line) is 0.05-0.08 U at the
# top sample point, y = 0.99 L: the one-sided Shepard interpolation below the lid.
scene: cavity_adami_morris
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 1.075e-3]}
materials:
  - name: water
    rest_density: 1010.47     # kg/m^2: summation density of the initial lattice (h = 1.3 dx), p(t = 0) = 0
    viscosity: 1.0e-3         # Pa s
    eos: {type: tait, sound_speed: 0.02, gamma: 1.0}   # p = c^2 (rho - rho0)
initial_conditions:
  builder: lattices
  lattices:
    # fluid at cell centres, dx = 2.5e-5 m, m = rho dx^2
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    # walls: three rows at the fluid spacing; the lid rows (moving) span the corners
    - {material: water, boundary: true, min: [-7.5e-5, 1.0e-3], max: [1.075e-3, 1.075e-3], spacing: 2.5e-5,
       density: 1000.0, velocity: [1.0e-3, 0.0]}
    - {material: water, boundary: true, min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 0.0], spacing: 2.5e-5, density: 1000.0}
    - {material: water, boundary: true, min: [-7.5e-5, 0.0], max: [0.0, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    - {material: water, boundary: true, min: [1.0e-3, 0.0], max: [1.075e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 3.25e-5}   # 1.3 dx
physics:
  summation_density: {}                                  # fluid; the walls take the extrapolated state
  equation_of_state: {boundary_pressure: extrapolated}   # Adami et al. 2012, eqs. 27-28
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris, boundary_velocity: extrapolated}   # Adami et al. 2012, eqs. 22-23
  xsph: {epsilon: 0.3, shifting: 10.0}
  boundary_force: {D: 1.0e-5, r0: 2.5e-5, n1: 12, n2: 4}
time:
  mode: fixed
  dt: 5.0e-5
  end: 3.0
  progress_every: 2000
  # statistically steady: the mean of the 8 x 8 cell-averaged velocity over 0.5 s windows (sampled
  # every 100 steps) changes by less than 2.5 % from one window to the next
  steady_state: {tolerance: 0.025, every_steps: 10000, cells: 8, sample_every: 100}
output: {directory: output/cavity_adami_morris, every_time: 0.1}
decomposition: {type: slab, axis: 0}
