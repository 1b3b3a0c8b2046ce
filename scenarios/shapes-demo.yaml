# Shapes demo (capsules and walls plugins): 1 200 glass beads poured through
# a plate with a circular hole (the outlet of a flat-bottomed hopper) onto a
# rounded plate. Under the outlet two fixed capsule bars split the stream,
# and three mobile capsules lie across them; the beads knock them about. Every new
# detector works here: sphere-plate-with-hole, sphere-rounded-plate,
# sphere-capsule and capsule-capsule. Open shapes-demo.xmf in ParaView.
vedo: 1
plugins: [spheres, walls, capsules, contact-laws]
system:
  dt: 1.0e-5
  end_time: 0.6
  skin: 6.0e-4
  output: {file: shapes-demo.h5, every: 0.01}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.5e-3, density: 2500, group: beads}
  # The hopper's floor: 6 mm thick, an outlet of 10 mm radius (6.7 bead diameters).
  outlet: {shape: plate-with-hole, half_length_x: 0.03, half_length_y: 0.03, thickness: 0.006,
           hole_radius: 0.01, density: 7800, behavior: fixed, group: walls}
  # Square walls 13 cm wide, crossing at the hopper's corners.
  side: {shape: plate, half_length_x: 0.065, half_length_y: 0.065, density: 7800, behavior: fixed, group: walls}
  # The receiving tray: a 16 x 16 cm rectangle swept by a 4 mm sphere.
  tray: {shape: rounded-plate, half_length_x: 0.08, half_length_y: 0.08, radius: 0.004,
         density: 7800, behavior: fixed, group: walls}
  bar: {shape: capsule, radius: 3.0e-3, half_length: 0.07, density: 7800, behavior: fixed, group: bars}
  rod: {shape: capsule, radius: 2.5e-3, half_length: 0.02, density: 2500, group: rods}
objects:
  - random_fill: {models: [{model: bead, count: 1200}], box: {lo: [-0.023, -0.023, 0.076], hi: [0.023, 0.023, 0.2]}, seed: 7}
  - {model: outlet, position: [0, 0, 0.07]}
  - {model: side, position: [-0.025, 0, 0.135], axis: [1, 0, 0]}
  - {model: side, position: [0.025, 0, 0.135], axis: [-1, 0, 0]}
  - {model: side, position: [0, -0.025, 0.135], axis: [0, 1, 0]}
  - {model: side, position: [0, 0.025, 0.135], axis: [0, -1, 0]}
  - {model: tray, position: [0, 0, 0]}
  - {model: bar, position: [-0.012, 0, 0.03], axis: [0, 1, 0]}
  - {model: bar, position: [0.012, 0, 0.03], axis: [0, 1, 0]}
  - {model: rod, position: [0, -0.015, 0.0356], axis: [1, 0, 0]}
  - {model: rod, position: [0, 0, 0.0356], axis: [1, 0, 0]}
  - {model: rod, position: [0, 0.015, 0.0356], axis: [1, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
  - between: [beads, bars]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
  - between: [beads, rods]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.3, friction: 0.5}
  - between: [rods, bars]
    solver: spring-dashpot-friction
    params: {kn: 2.0e3, restitution: 0.3, friction: 0.6}
  - between: [rods, rods]
    solver: spring-dashpot-friction
    params: {kn: 2.0e3, restitution: 0.3, friction: 0.6}
