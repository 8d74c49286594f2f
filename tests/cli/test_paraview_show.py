#!/usr/bin/env python3
"""python/dpmapp/paraview_show.py in ParaView itself: pvpython, rendering off screen, draws a run to a PNG.

A few beads resting on a floor (written here) run with a 'vtk' output; the script renders the last snapshot.
The picture must exist, have the asked-for size, and show something: not one flat colour (an empty scene is
the background only), and beads over a good part of it. Registered by tests/CMakeLists.txt only where CMake finds pvpython.

Usage: test_paraview_show.py <path to dpmapp> <path to pvpython> <source dir>   (the project's .venv python)
"""
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib.image
import numpy as np

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
PVPYTHON = pathlib.Path(sys.argv[2]).resolve()
ROOT = pathlib.Path(sys.argv[3]).resolve()

CASE = """simulation:
  end_time: 0.02 s
  gravity: [0, 0, -9.81]
  domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 2e-3}
particles:
  - {type: lattice, species: [glass], radius: 0.4 mm, spacing: 1 mm,
     region: {min: [0.5 mm, 0.5 mm, 0.5 mm], max: [4.5 mm, 4.5 mm, 1.5 mm]}}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
outputs:
  - {type: vtk, interval: 0.01 s}
"""


class ParaviewShow(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_paraview_"))
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {self.tmp}", file=sys.stderr)
        else:
            self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def run_checked(self, *command):
        result = subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=300)
        self.assertEqual(result.returncode, 0, f"{' '.join(map(str, command))}:\n{result.stdout}\n{result.stderr}")
        return result

    def test_renders_the_particles_to_a_png(self):
        (self.tmp / "beads.yaml").write_text(CASE)
        folder = self.tmp / "run"
        self.run_checked(DPMAPP, "run", self.tmp / "beads.yaml", "-o", folder)
        picture = self.tmp / "beads.png"
        self.run_checked(PVPYTHON, "--force-offscreen-rendering", ROOT / "python/dpmapp/paraview_show.py", folder,
                         "--screenshot", picture, "--resolution", 320, 240)
        image = matplotlib.image.imread(picture)
        self.assertEqual(image.shape[:2], (240, 320))
        rgb = image[..., :3]
        self.assertGreater(len(np.unique(rgb.reshape(-1, 3), axis=0)), 10, "the picture is flat: nothing was drawn")
        # The beads fill a good part of the picture (the camera is fitted to them): not just a few pixels.
        background = rgb[0, 0]
        drawn = np.abs(rgb - background).max(axis=2) > 0.05
        self.assertGreater(drawn.mean(), 0.05, "less than 5% of the picture differs from the background")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
