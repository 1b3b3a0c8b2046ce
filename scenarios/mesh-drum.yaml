# A rotating drum from a CAD-style mesh: drum.obj (written by
# meshes/make_drum.py: 48 facets, R = 0.1 m, 8 cm long, both end plates)
# turns at 3 rad/s about its axis (world y) with 400 glass beads inside.
# Open mesh-drum.xmf in ParaView: the "walls" grid is the drum.
vedo: 1
plugins: [spheres, meshes, contact-laws]
system:
  dt: 2.0e-5
  end_time: 1.0
  output: {file: mesh-drum.h5, every: 0.02}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 4.0e-3, density: 2500, behavior: mobile, group: beads}
  drum: {shape: mesh, file: meshes/drum.obj, density: 0, group: walls,
         behavior: {law: prescribed, angular_velocity: [0, 3, 0]}}
objects:
  - random_fill: {models: [{model: bead, count: 400}], box: {lo: [-0.06, -0.035, -0.06], hi: [0.06, 0.035, 0.06]}, seed: 1}
  # Local z (the drum's axis) along world y.
  - {model: drum, position: [0, 0, 0], orientation: [0.70710678118654757, -0.70710678118654757, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
