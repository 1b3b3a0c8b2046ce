# The spring mattress of Yang & Hsieh (2005), section 5.1, Figs. 11-13.
#
# A red ball (radius 0.8) at speed 3.0 falls onto a 41 x 41 mattress of blue
# balls (radius 0.15) held by four fixed cylinders along its edges. Blue-blue
# and blue-cylinder pairs are two-way springs bonded once, at the start, to
# their initial neighbours (the four lattice neighbours; an edge ball also to
# the cylinder beside it); red-blue is a one-way (compression-only) spring
# found by the broad phase. Interaction instances: 2*41*40 + 4*41 = 3444 bonds
# plus the few red-blue candidates (the paper: ~3,700 with its strategy).
#
# The paper gives only the geometry and the speed; the rest is chosen here
# (consistent units: length, s, kg; "units" in the paper):
#   spacing a = 0.30     the blue balls just touch (2 x 0.15): bonds have zero
#                        rest overlap, diagonals (gap 0.124) are not bonded
#   density 1000         both balls: m_blue = 14.14, m_red = 2144.7 (152 blues)
#   k = 1.0e5            blue-blue and blue-cylinder bonds. Lattice wave speed
#                        c = a sqrt(k/m) = 25.2 /s, so the in-plane wave
#                        crosses the 6-unit half width in 0.24 s while the ball
#                        is pressing in: it reflects from the fixed edges
#                        during the impact, as in Fig. 13
#   k_rb = 1.0e6         red-blue one-way spring: stiff enough that the red
#                        ball's overlap with a blue stays below ~0.02 (13 % of
#                        the blue radius)
#   dt = 1.0e-4          omega_max^2 <= 8k/m + k_rb/m (Gershgorin: four bonds
#                        at any angle plus the red contact) -> omega_max = 357,
#                        omega_max dt = 0.036, energy error bound 3e-4
#   no damping           the springs conserve energy: the ball leaves with what
#                        the mattress does not keep as vibration
#   no gravity           the paper mentions none for this example; without it
#                        the mattress starts at rest and unstressed, and the
#                        ball's rebound is the mattress's doing alone
# The cylinders (radius 0.15, axis one spacing beyond the last row) act like
# a fixed row of ghost balls: same rest gap, same spring.
#
# Run:   vedo-sim run scenarios/mattress.yaml        (~1 min on one core)
# Plots: docs/mattress.md
vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 1.0e-4
  end_time: 2.4
  output: {file: mattress.h5, every: 0.01}
models:
  red: {shape: sphere, radius: 0.8, density: 1000, group: red}
  blue: {shape: sphere, radius: 0.15, density: 1000, group: blue}
  # Fixed: density plays no role.
  edge: {shape: cylinder, radius: 0.15, half_length: 6.15, density: 1000, behavior: fixed, group: boundary}
objects:
  # 0.05 above the centre ball: first touch at t = 0.0167 s.
  - {model: red, position: [0, 0, 1.0], velocity: [0, 0, -3.0]}
  - lattice: {model: blue, type: sc, origin: [-6, -6, 0], spacing: 0.3, count: [5, 5, 1]}
  - {model: edge, position: [0, -6.3, 0], axis: [1, 0, 0]}
  - {model: edge, position: [0, 6.3, 0], axis: [1, 0, 0]}
  - {model: edge, position: [-6.3, 0, 0], axis: [0, 1, 0]}
  - {model: edge, position: [6.3, 0, 0], axis: [0, 1, 0]}
interactions:
  # The tolerance only absorbs rounding of the lattice positions.
  - between: [blue, blue]
    solver: two-way-spring
    bonds: {initial-neighbours: {tolerance: 1.0e-3}}
    params: {k: 1.0e5}
  - between: [blue, boundary]
    solver: two-way-spring
    bonds: {initial-neighbours: {tolerance: 1.0e-3}}
    params: {k: 1.0e5}
  - between: [red, blue]
    solver: one-way-spring
    params: {k: 1.0e6}
