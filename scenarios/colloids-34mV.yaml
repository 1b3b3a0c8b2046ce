# The paper's section 5.3 (Yang & Hsieh 2005, Fig. 19-21; after ref. [7]):
# centrifugal casting of 400 trimodal colloidal alpha-Al2O3 particles in water,
# 2D (the xy plane), centrifugal 3000 g to the left (-x) and gravity down (-y).
# Zeta potential 34 mV: a copy of colloids.yaml (56 mV) with only zeta_potential changed.
#
# Material and medium, with sources:
# * Hamaker constant A = 3.67e-20 J: alpha-Al2O3 / water / alpha-Al2O3 from
#   Lifshitz theory, L. Bergstrom, Adv. Colloid Interface Sci. 70 (1997) 125,
#   Table 4 (values in the literature range from 3.67e-20 to about 5e-20 J).
# * Ionic strength 0.1 mM (1:1 electrolyte, e.g. the HNO3 of a slip at pH 4):
#   Debye length 30.4 nm, so that the double layer acts "at the long range"
#   as the paper says (it does not state the ionic strength): 56, 52 and
#   34 mV have energy barriers of 435, 370 and 142 kT, 4 mV none, and the
#   stabilised particles stay apart in the suspension. docs/colloids.md
#   gives the choice, and 1 mM (Debye length 9.6 nm) for comparison.
# * Water at 25 C: viscosity 8.9e-4 Pa s, relative permittivity 78.5,
#   density 997 kg/m^3 (CRC Handbook of Chemistry and Physics).
# * Al2O3 density 3970 kg/m^3, Poisson's ratio 0.22 (Munro, J. Am. Ceram.
#   Soc. 80 (1997) 1919: E = 380-400 GPa, nu = 0.22-0.23).
# * Young's modulus SOFTENED to 380 MPa (1e-3 of 380 GPa) so that the JKR
#   contact can be integrated with dt = 1.5e-9 s: with the real modulus the
#   contact frequency of two 0.175 um spheres (k = 2 E* a0 ~ 180 N/m) would
#   need dt < 1e-9 s... 5e-10 s. The momentum relaxation time m/(6 pi mu a)
#   is 3e-8 to 7e-8 s, so the Langevin (GJF) integrator, which is exact for
#   the drag at any dt, is not what limits dt.
# * Work of adhesion W = A / (12 pi D0^2) = 0.036 J/m^2 with Israelachvili's
#   contact separation D0 = 0.165 nm (Intermolecular and Surface Forces, 3rd
#   ed., section 13.6), i.e. consistent with the Hamaker constant.
# * JKR replaces DLVO below h_c = 4 nm (the paper); DLVO acts to 182 nm
#   (6 Debye lengths, where it is 3 % of the centrifugal force on one
#   particle), shifted to vanish there.
# The sphere-sphere detector (spheres plugin) reports every pair within the
# solver's influence range (its maxGap), so no other detector is needed.
# Walls: the mould is modelled as frictionless Hertz contact (no DLVO with
# the wall), with the same softened modulus.
vedo: 1
plugins: [spheres, walls, contact-laws, colloids]
system:
  dt: 1.5e-9
  end_time: 5.0e-3
  output: {file: colloids-34mV.h5, every: 5.0e-5}
  fields:
    - {type: acceleration, a: [-29430, 0, 0]}   # centrifugal, 3000 g to the left
    - {type: gravity, g: [0, -9.81, 0]}
  skin: 3.0e-8
  seed: 1
  max_overlap_ratio: 0.3
models:
  large:  {shape: sphere, radius: 0.275e-6, density: 3970, group: particles, behavior: &medium {law: langevin, viscosity: 8.9e-4, temperature: 298.15, fluid_density: 997, plane: xy}}
  medium: {shape: sphere, radius: 0.225e-6, density: 3970, group: particles, behavior: *medium}
  small:  {shape: sphere, radius: 0.175e-6, density: 3970, group: particles, behavior: *medium}
  wall:   {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  # 40 % area density: 400 discs of these radii cover 64.9 um^2 of 162.3 um^2.
  - random_fill:
      models: [{model: large, count: 80}, {model: medium, count: 240}, {model: small, count: 80}]
      box: {lo: [0, 0, 0], hi: [12.74e-6, 12.74e-6, 0]}
      seed: 3
      min_gap: 1.0e-8
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - {model: wall, position: [12.74e-6, 0, 0], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}
  - {model: wall, position: [0, 12.74e-6, 0], axis: [0, -1, 0]}
interactions:
  - between: [particles, particles]
    solver: dlvo-jkr
    params: {hamaker: 3.67e-20, zeta_potential: 0.034, ionic_strength: 1.0e-4, temperature: 298.15,
             relative_permittivity: 78.5, youngs_modulus: 3.8e8, poisson_ratio: 0.22,
             work_of_adhesion: 0.036, cutoff_gap: 4.0e-9, range: 1.82e-7, damping: 0.3}
  - between: [particles, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 3.8e8, poisson_ratio: 0.22, restitution: 0.3, friction: 0}
# Sedimentation progress (fraction in the sediment, its packing and
# thickness, the mean distance from the centrifugal wall at x = 0) and
# cluster statistics, stored under /measurements and printed after the run.
measurements:
# A sediment link is a surface gap below 60 nm: two Debye lengths, shorter
# than the DLVO range, so the suspension (gaps 50-200 nm, held apart by the
# double layer) does not percolate to the wall through links.
  sediment: {type: colloid-sediment, group: particles, wall_point: [0, 0, 0], direction: [-1, 0, 0],
             link_gap: 6.0e-8}
  clusters: {type: colloid-clusters, group: particles}
