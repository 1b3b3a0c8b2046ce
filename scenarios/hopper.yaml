# A conical hopper from an STL file, filled from above and then discharged:
# meshes/hopper.stl (written by meshes/make_hopper.py: a 31-degree cone from
# a 40 mm outlet to a 160 mm bin, 64 facets, in mm, scaled here to metres).
# 1500 glass beads (d = 5 mm, the outlet is 8 diameters) stream in at
# 10 000 beads/s for 0.15 s onto a gate under the outlet; the gate (a plate,
# prescribed with start) slides away at t = 0.6 s and the hopper empties onto
# a floor 0.3 m below. `discharged` counts the mass below z = -0.05 m over
# time (its slope is the discharge rate).
# Run: vedo-sim run hopper.yaml; open hopper.xmf in ParaView (the "walls"
# grid is the hopper, the gate and the floor).
vedo: 1
plugins: [spheres, walls, meshes, contact-laws]
system:
  dt: 2.0e-5
  end_time: 1.6
  output: {file: hopper.h5, every: 0.02}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
materials:
  glass: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, density: 2500}
  steel: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, density: 7800}
  pairs:
    - {between: [glass, glass], restitution: 0.5, friction: 0.5}
    - {between: [glass, steel], restitution: 0.5, friction: 0.3}
models:
  bead: {shape: sphere, radius: 2.5e-3, material: glass, behavior: mobile, group: beads}
  hopper: {shape: mesh, file: meshes/hopper.stl, scale: 0.001, material: steel, density: 0,
           behavior: fixed, group: walls}
  gate: {shape: plate, half_length_x: 0.05, half_length_y: 0.05, material: steel, density: 0,
         group: walls, behavior: {law: prescribed, velocity: [0.5, 0, 0], start: 0.6}}
  floor: {shape: plane, material: steel, density: 0, behavior: fixed, group: walls}
objects:
  - {model: hopper, position: [0, 0, 0]}
  - {model: gate, position: [0, 0, -0.0005]}
  - {model: floor, position: [0, 0, -0.3]}
insert:
  - model: bead
    face: {centre: [0, 0, 0.15], normal: [0, 0, -1], half_length_x: 0.05, half_length_y: 0.05}
    rate: 10000
    start: 0
    end: 0.15
    velocity: [0, 0, -0.5]
    seed: 1
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
  - between: [beads, walls]
    solver: hertz-mindlin
measurements:
  discharged: {type: plane-passage, group: beads, point: [0, 0, -0.05], normal: [0, 0, -1]}
