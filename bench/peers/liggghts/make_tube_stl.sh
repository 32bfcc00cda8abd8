#!/usr/bin/env bash
# Writes an ASCII STL of an open tube (no caps) with its axis along y, standing on y = 0:
#   make_tube_stl.sh OUT.stl RADIUS HEIGHT [SEGMENTS [ASPECT]]
# The wall is SEGMENTS flat facets around, a regular polygon circumscribed about the circle (each facet
# touches the circle of RADIUS along its middle, so nothing inside RADIUS is cut off), and is cut
# into rings about ASPECT facet widths tall, so that no triangle is a sliver (LIGGGHTS warns below
# 0.5 deg; ASPECT 4 gives angles of 14 deg and above).
# Normals point inwards (towards the axis); LIGGGHTS' mesh walls push from either side anyway.
set -euo pipefail
out=$1 radius=$2 height=$3 segments=${4:-96} aspect=${5:-4}
awk -v R="$radius" -v H="$height" -v N="$segments" -v A="$aspect" 'BEGIN {
  pi = atan2(0, -1)
  Rv = R / cos(pi / N)   # vertex radius of the circumscribed polygon
  width = 2 * Rv * sin(pi / N)
  rings = int(H / (A * width) + 0.5); if (rings < 1) rings = 1
  printf "solid tube\n"
  for (i = 0; i < N; ++i) {
    a0 = 2 * pi * i / N; a1 = 2 * pi * (i + 1) / N; am = 0.5 * (a0 + a1)
    x0 = Rv * cos(a0); z0 = Rv * sin(a0); x1 = Rv * cos(a1); z1 = Rv * sin(a1)
    nx = -cos(am); nz = -sin(am)
    for (k = 0; k < rings; ++k) {
      y0 = H * k / rings; y1 = H * (k + 1) / rings
      facet(nx, nz, x0, y0, z0, x1, y0, z1, x1, y1, z1)
      facet(nx, nz, x0, y0, z0, x1, y1, z1, x0, y1, z0)
    }
  }
  printf "endsolid tube\n"
}
function facet(nx, nz, ax, ay, az, bx, by, bz, cx, cy, cz) {
  printf "  facet normal %.9g 0 %.9g\n    outer loop\n", nx, nz
  printf "      vertex %.9g %.9g %.9g\n", ax, ay, az
  printf "      vertex %.9g %.9g %.9g\n", bx, by, bz
  printf "      vertex %.9g %.9g %.9g\n", cx, cy, cz
  printf "    endloop\n  endfacet\n"
}' > "$out"
