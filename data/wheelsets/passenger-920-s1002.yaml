# Standard-gauge (1435 mm) passenger-coach wheelset: 920 mm wheels with the S1002 profile on
# an axle with 130 mm journals. Lengths in metres, lateral positions y from the wheelset centre
# (left wheel side; the right side is its mirror image). Format: docs/fem-mesh.md.
#
# Sources of the dimensions (typical values, not one manufacturer's drawing):
#  - running_radius 0.460: nominal new wheel diameter 920 mm (UIC 510-2 wheel diameters of
#    passenger stock; EN 13979-1 wheel design).
#  - semi_base 0.750 and rim inner face 0.680: back-to-back distance 1360 mm (EN 13260,
#    UIC 510-2) and the S1002 running circle 70 mm outside the flange back (EN 13715), giving the
#    usual 1500 mm between the running circles.
#  - rim width 0.130: the lateral extent of the S1002 definition (-70 mm to +60 mm about the
#    running circle, EN 13715); rim inner diameter 0.790 leaves 65 mm of rim under the tread of
#    a new wheel, of which about 40 mm is wear allowance down to the 840 mm last-turning diameter
#    (UIC 510-2).
#  - axle: journal 130 mm x 190 mm for the common 130 mm cartridge bearing, dust guard 165 mm,
#    wheel seat 194 mm x 190 mm, body 165 mm: proportions of EN 13104 / UIC 811-1 passenger
#    axles; bearing centres 2000 mm apart (the usual UIC passenger-bogie value), bearing seat
#    width 160 mm.
#  - wheel hub 290 mm x 190 mm, straight web 30 mm thick centred on the rim: proportions of
#    EN 13979-1 monobloc wheels of this size (real webs are curved and tapered; this model keeps
#    a straight web of constant thickness).
#  - material: wheel and axle steels (EN 13261 / EN 13262): E 206 GPa, nu 0.3, 7850 kg/m^3.
name: passenger-920-s1002
profile: S1002
running_radius: 0.460
semi_base: 0.750
axle:
  length: 2.190
  journal: {diameter: 0.130, length: 0.190}
  dust_guard: {diameter: 0.165, length: 0.025}
  wheel_seat: {diameter: 0.194, length: 0.190}
  body_diameter: 0.165
  bearing_centre_distance: 2.000
  bearing_width: 0.160
wheel:
  hub: {diameter: 0.290, length: 0.190}
  web: {thickness: 0.030, offset: 0.0}
  rim: {inner_diameter: 0.790, width: 0.130, inner_face_y: 0.680}
material: {youngs_modulus: 2.06e11, poisson_ratio: 0.3, density: 7850}
# The reference discretization: 2 degree step as in manual 28.4.1, section sizes chosen by
# convergence (docs/fem-mesh.md "Choice of the reference section"): every free-free mode below
# 2.5 kHz within 1.8 % of a section 2.5x finer in the axle and 2x finer in wheel and tread
# (wheel modes within 1 %), 106 457 nodes at 2 degrees. Tests and quick looks override these
# from the command line (--step-deg 15 --size 0.03 --tread-size 0.01).
mesh: {step_deg: 2, axle_size: 0.050, wheel_size: 0.020, tread_size: 0.010}
