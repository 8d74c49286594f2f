#!/usr/bin/env python3
"""Writes hopper.stl: a conical hopper shell, radius 40 mm at z = 40 mm narrowing to an outlet of radius
15 mm at z = 0 (48 segments, ASCII STL, coordinates in mm)."""
import math
import pathlib

SEGMENTS, TOP_R, OUTLET_R, HEIGHT = 48, 40.0, 15.0, 40.0


def main():
    lines = ["solid hopper"]
    for k in range(SEGMENTS):
        a0, a1 = 2 * math.pi * k / SEGMENTS, 2 * math.pi * (k + 1) / SEGMENTS
        top0 = (TOP_R * math.cos(a0), TOP_R * math.sin(a0), HEIGHT)
        top1 = (TOP_R * math.cos(a1), TOP_R * math.sin(a1), HEIGHT)
        bot0 = (OUTLET_R * math.cos(a0), OUTLET_R * math.sin(a0), 0.0)
        bot1 = (OUTLET_R * math.cos(a1), OUTLET_R * math.sin(a1), 0.0)
        for tri in [(bot0, bot1, top1), (bot0, top1, top0)]:
            lines.append(" facet normal 0 0 0\n  outer loop")
            lines += [f"   vertex {x:.6f} {y:.6f} {z:.6f}" for x, y, z in tri]
            lines.append("  endloop\n endfacet")
    lines.append("endsolid hopper")
    (pathlib.Path(__file__).parent / "hopper.stl").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
