vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 1.0e-5
  end_time: 1.0e-3
  output: {file: out.h5, every: 1.0e-4, checkpoint: true}
  periodic: {axes: [x, y], lo: [-0.05, -0.05, 0], hi: [0.05, 0.05, 0.1]}
  zone: {lo: [-1, -1, -1], hi: [1, 1, 1]}
  relax: {steps: 10, overlap: 0.01}
  max_bodies: 500
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads, density_factor: 10}
  big: {shape: sphere, radius: 2.0e-3, density: 2500, group: beads, behavior: {law: prescribed, velocity: [0, 0, -0.1]}}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - lattice: {model: bead, type: fcc, origin: [0, 0, 0.01], spacing: 0.003, count: [2, 2, 2]}
  - random_fill: {models: [{model: bead, count: 20}, {model: big, count: 3}], cylinder: {base: [0, 0, 0.03], axis: [0, 0, 1], radius: 0.02, height: 0.02}, seed: 3, min_gap: 1.0e-4}
  - random_fill: {model: bead, count: 10, cone: {base: [0, 0, 0.06], radius_base: 0.005, radius_top: 0.02, height: 0.02}}
  - {model: bead, id: 1000, position: [0, 0, 0.09], velocity: [0, 0, -1], angular_velocity: [1, 0, 0], orientation: [1, 0, 0, 0]}
  - {model: floor, position: [0, 0, 0], axis: [0, 0, 1]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: spring-dashpot-friction
    params: {kn: 1000, restitution: 0.5, friction: 0.5}
