# "dense" micro-benchmark (bench/dense/DENSE.md): 32 000 spheres (d = 2 mm) on an fcc
# lattice, L = 20 cubic cells per side, nearest-neighbour distance 0.999 d, periodic in
# x, y, z, so that every sphere overlaps its 12 neighbours by 0.001 d (192 000 contacts)
# for the whole run and no neighbour list is rebuilt. Hertz-Mindlin with tangential
# history, E = 5 MPa, nu = 0.45, e = 0.5, mu = 0.5; dt = 1 us; skin 0.1 d.
# vedo-sim has no warm-up run: this runs 1100 steps (the peers' 100 warm-up + 1000 timed)
# and bench/dense/compare reports the rate over all 1100 (its clock starts after the set-up).
# The bodies are at rest and the net force on each is zero by symmetry.
#   spacing = 0.999 * 2e-3 = nearest-neighbour distance; cubic cell a = spacing * sqrt(2)
#   box [0, 20 a) per axis, sites shifted by a/4 so that none sits on the boundary.
vedo: 1
plugins: [spheres, contact-laws]
system:
  dt: 1.0e-6
  end_time: 1.1e-3
  output: {file: dense.h5, every: 1.1e-3}
  skin: 2.0e-4
  periodic: {axes: [x, y, z], lo: [0, 0, 0], hi: [0.056511973952428893, 0.056511973952428893, 0.056511973952428893]}
models:
  grain: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: grains}
objects:
  - lattice: {model: grain, type: fcc, origin: [0.00070639967440536112, 0.00070639967440536112, 0.00070639967440536112], spacing: 0.0019980000000000002, count: [20, 20, 20]}
interactions:
  - between: [grains, grains]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.45, restitution: 0.5, friction: 0.5, tangential: liggghts}
