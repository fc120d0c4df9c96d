# The default hexapod with its twelve hinges given by their geometry (issue 27): a two-axis square
# bar of 17-4PH whose FEA gives the paper's hinge figures, 1/C_θθ = 1.17e3 N·m/rad (a pure moment's
# bend) and 3.15e8 N/m axially, at the default level 5 (found by iterating throat and side on the
# FEA; docs/physics.md, "The paper's hinge as a part"). Its stress at the 2.5° stop is about
# 1420 MPa, not the paper's 574 MPa: a circular notch that bends as the paper's does at that stress
# needs a radius of about 130 mm. The first run meshes and solves it (about 40 s on two cores);
# later runs read the result from the FEA cache.
schema_version: 1
include: ../hexapod.yaml
hinge:
  geometry:
    kind: two_axis_square
    radius_mm: 20
    throat_mm: 3.218
    side_mm: 21.29
    notch_distance_mm: 44
    land_mm: 5
