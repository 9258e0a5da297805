#!/usr/bin/python3
"""The part sliced into wound_disk.gcode: a disk of 20 mm diameter and
0.2 mm thickness (one layer), centred on the origin, as an ASCII STL.

    scenarios/gcode/make_part.py OUT.stl
"""
import math
import sys

RADIUS_MM = 10.0
HEIGHT_MM = 0.2
SIDES = 96


def facet(out, a, b, c):
    ux, uy, uz = (b[i] - a[i] for i in range(3))
    vx, vy, vz = (c[i] - a[i] for i in range(3))
    n = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
    norm = math.sqrt(sum(x * x for x in n)) or 1.0
    out.write("facet normal %g %g %g\n outer loop\n" % tuple(x / norm for x in n))
    for p in (a, b, c):
        out.write("  vertex %.6f %.6f %.6f\n" % p)
    out.write(" endloop\nendfacet\n")


def main(path):
    ring = [(RADIUS_MM * math.cos(2 * math.pi * k / SIDES),
             RADIUS_MM * math.sin(2 * math.pi * k / SIDES)) for k in range(SIDES)]
    with open(path, "w") as out:
        out.write("solid disk\n")
        for k in range(SIDES):
            (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % SIDES]
            facet(out, (0, 0, HEIGHT_MM), (x0, y0, HEIGHT_MM), (x1, y1, HEIGHT_MM))
            facet(out, (0, 0, 0), (x1, y1, 0), (x0, y0, 0))
            facet(out, (x0, y0, 0), (x1, y1, 0), (x1, y1, HEIGHT_MM))
            facet(out, (x0, y0, 0), (x1, y1, HEIGHT_MM), (x0, y0, HEIGHT_MM))
        out.write("endsolid disk\n")


if __name__ == "__main__":
    main(sys.argv[1])
