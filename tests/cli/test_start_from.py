#!/usr/bin/env python3
"""Starting a run from another run's output (issue 13, item 7; docs/protocol.md, 'Preparing a scene once').

A fill runs with an hdf5 output; a second case inserts its particles with `from_file` naming the fill's
particles.h5. Checked with independent readers (h5py, Python's own FNV-1a): the second run's folder records where
it started from, in run.yaml's header and in summary.json 'started_from' (the absolute path, the snapshot, the
source's final time as its /time lists it, the file's checksum); its first snapshot holds the fill's last one's
positions and velocities bit for bit; a pinned checksum refuses a fill made again with other results; a missing
fill is a clear error (exit code 2).
Usage: test_start_from.py <path to dpmapp>
"""
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

DPMAPP = pathlib.Path(sys.argv[1]).resolve()

FILL = """simulation:
  name: fill
  end_time: 0.01 s
  domain: {{min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
  gravity: [0, 0, {g}]
species:
  - {{name: glass, density: 2500}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}}
walls:
  - {{type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}}
particles:
  - {{type: lattice, species: glass, radius: 1 mm, spacing: 3 mm, region: {{min: [0.002, 0.002, 0.002], max: [0.018, 0.018, 0.008]}}}}
outputs:
  - {{type: hdf5, every_steps: 100, contacts: false}}
"""

NEXT = """simulation:
  name: next
  end_time: 0.001 s
  domain: {{min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}
species:
  - {{name: glass, density: 2500}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-3 s}}
particles:
  - {{type: from_file, file: fill_output/particles.h5{keys}}}
outputs:
  - {{type: hdf5, every_steps: 100, contacts: false}}
"""


def fnv1a64(data):
    h = 0xcbf29ce484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return f"fnv1a64:{h:016x}"


def dpmapp(*args, cwd):
    return subprocess.run([str(DPMAPP), *map(str, args)], capture_output=True, text=True, timeout=300, cwd=cwd)


class StartFrom(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_start_from_"))
        self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def fill(self, g=-9.81):
        (self.tmp / "fill.yaml").write_text(FILL.format(g=g))
        r = dpmapp("run", "fill.yaml", "-o", "fill_output", "--overwrite", cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return self.tmp / "fill_output" / "particles.h5"

    def next_case(self, keys=""):
        (self.tmp / "next.yaml").write_text(NEXT.format(keys=keys))

    def test_the_run_records_its_source_and_starts_from_its_state(self):
        source = self.fill()
        checksum = fnv1a64(source.read_bytes())
        with h5py.File(source, "r") as f:
            times = f["time"][:]
            last = f["snapshots"][f"{len(times) - 1:06d}"]
            position, velocity = last["position"][:], last["velocity"][:]
        self.next_case()
        r = dpmapp("run", "next.yaml", "-o", "next_output", cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        folder = self.tmp / "next_output"
        header = (folder / "run.yaml").read_text().splitlines()[0]
        self.assertEqual(header, f"# started from {source.resolve()} (snapshot {len(times) - 1} of {len(times)}, "
                                 f"t = {float(times[-1])!r} s; the source ended at t = {float(times[-1])!r} s; {checksum})")
        started = json.loads((folder / "summary.json").read_text())["started_from"]
        self.assertEqual(len(started), 1)
        self.assertEqual(started[0]["path"], str(source.resolve()))
        self.assertEqual(started[0]["final_time"], float(times[-1]))
        self.assertEqual(started[0]["snapshot"], len(times) - 1)
        self.assertEqual(started[0]["checksum"], checksum)
        self.assertEqual(started[0]["particles"], len(position))
        with h5py.File(folder / "particles.h5", "r") as f:
            # The case record finds the case's path below run.yaml's 'started from' line.
            self.assertEqual(pathlib.Path(f["case"].attrs["path"]).name, "next.yaml")
            first = f["snapshots"]["000000"]
            order = np.argsort(first["id"][:])  # ids in the order read; the store is sorted by cell since
            np.testing.assert_array_equal(first["position"][:][order], position)  # bit for bit
            np.testing.assert_array_equal(first["velocity"][:][order], velocity)

    def test_a_pinned_checksum_refuses_a_fill_made_again(self):
        source = self.fill()
        self.next_case(f', checksum: "{fnv1a64(source.read_bytes())}"')
        self.assertEqual(dpmapp("check", "next.yaml", cwd=self.tmp).returncode, 0)
        self.fill(g=-5.0)  # made again, other results
        r = dpmapp("check", "next.yaml", cwd=self.tmp)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn(f"is not the file this case was set up with: its checksum is {fnv1a64(source.read_bytes())}",
                      r.stderr)

    def test_a_missing_fill_is_a_clear_error(self):
        self.next_case()
        r = dpmapp("check", "next.yaml", cwd=self.tmp)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("next.yaml:10:29: error: the file 'fill_output/particles.h5' does not exist", r.stderr)
        self.assertIn("fill_output/particles.h5' does not exist: has the run that writes it (its 'hdf5' output) been made?",
                      r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
