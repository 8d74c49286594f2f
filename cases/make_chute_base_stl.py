#!/usr/bin/env python3
"""Writes chute_base.stl, the rough base of cases/chute.yaml: a corrugated floor of V-shaped grooves running
across the flow (along y), period 2 mm (one bead diameter) and 1 mm deep, crests at z = 0 and x = 0, 2, 4 ...
32 mm, troughs at z = -1 mm, spanning y = 0-16 mm (ASCII STL, coordinates in mm).

Why grooves and not bumps: a base of glued beads (the usual rough chute base) needs fixed particles, which
dpmapp does not have yet (issue 13); a flat frictional base lets the layer slide as a plug. Grooves one bead
wide trap the bottom beads like a bumpy base does in the flow direction, with 4 triangles per groove.
The mesh stays within the periodic domain (walls have no periodic images): it starts and ends on a crest, so a
bead near the seam x = 0 / 32 mm touches the crest line there, as it would on an endless floor."""
import pathlib

PERIOD, DEPTH, LENGTH, WIDTH = 2.0, 1.0, 32.0, 16.0


def main():
    lines = ["solid chute_base"]
    n = round(LENGTH / PERIOD)
    for k in range(n):
        x0, xm, x1 = k * PERIOD, (k + 0.5) * PERIOD, (k + 1) * PERIOD
        for (xa, za), (xb, zb) in [((x0, 0.0), (xm, -DEPTH)), ((xm, -DEPTH), (x1, 0.0))]:
            a, b, c, d = (xa, 0.0, za), (xb, 0.0, zb), (xb, WIDTH, zb), (xa, WIDTH, za)
            for tri in [(a, b, c), (a, c, d)]:
                lines.append(" facet normal 0 0 0\n  outer loop")
                lines += [f"   vertex {x:.6f} {y:.6f} {z:.6f}" for x, y, z in tri]
                lines.append("  endloop\n endfacet")
    lines.append("endsolid chute_base")
    (pathlib.Path(__file__).parent / "chute_base.stl").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
