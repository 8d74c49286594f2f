#!/usr/bin/env python3
"""The 'hdf5' output read back by an independent reader (h5py): the documented layout (docs/output-layout.md),
units, dtypes and shapes, and values checked against other outputs and against physics.

A small packing settles in a box under gravity; `dpmapp run` writes the HDF5 file, a particle trace (CSV)
at the same moments and the final_state record. Then:
- every group, dataset and attribute of the layout is there, with its unit, dtype and shape;
- particle ids are unique; positions equal the trace's, and the last snapshot matches final_state.json;
- velocity, spin, force, torque and radius equal the trace's; species, radius bounds, mass and the initial
  state (no contact: force m g, no spin or torque, the random velocities without their mean) follow the case;
- every particle's total force is gravity plus the contact forces on it (and minus those it exerts);
- at rest, the walls' normal forces on the packing carry its weight (within 1%).

Usage: test_hdf5_layout.py <path to dpmapp> <source dir>   (run with the project's .venv python)
"""
import csv
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import h5py
import numpy as np

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
GRAVITY = np.array([0.0, 0.0, -9.81])


def trace_rows(f):
    """The particle trace's rows keyed by column name: its header cells are 'name [unit]'."""
    for row in csv.DictReader(f):
        yield {cell.split(" [", 1)[0]: value for cell, value in row.items()}

# 72 beads on a lattice fall a few mm onto a frictional floor between frictionless side walls and come to
# rest within about 0.15 s (the same packing as tests/integration/packing_case.hpp).
CASE = """simulation:
  end_time: 0.3 s
  time_step: 2e-5 s
  gravity: [0, 0, -9.81]
  domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 14 mm]}
  seed: 3
species:  # glass second: its index (1) is not the value an unset or zeroed species column would show
  - {name: smooth, density: 2500}
  - {name: glass, density: 2500}
contact_laws:
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, restitution: 0.2, contact_duration: 5e-4 s}
    tangential: {type: linear_coulomb, stiffness: 5, friction: 0.5}
  - species: [glass, smooth]
    normal: {type: linear_spring_dashpot, restitution: 0.2, contact_duration: 5e-4 s}
particles:
  - {type: lattice, species: [glass], radius: {type: uniform, min: 0.4 mm, max: 0.5 mm}, spacing: 1.05 mm,
     region: {min: [0.5 mm, 0.5 mm, 0.5 mm], max: [4.5 mm, 4.5 mm, 9 mm]}, random_velocity: 0.05}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: smooth, point: [0, 0, 0], normal: [1, 0, 0]}
  - {type: plane, species: smooth, point: [5 mm, 0, 0], normal: [-1, 0, 0]}
  - {type: plane, species: smooth, point: [0, 0, 0], normal: [0, 1, 0]}
  - {type: plane, species: smooth, point: [0, 5 mm, 0], normal: [0, -1, 0]}
outputs:
  - {type: hdf5, file: snapshots.h5, interval: 0.05 s}
  - {type: particle_trace, interval: 0.05 s, max_particles: 1000}
stages:
  - {type: final_state}
"""

PARTICLE_DATASETS = {  # name: (unit, dtype, columns)
    "id": ("1", np.uint64, None),
    "species": ("1", np.int32, None),
    "radius": ("m", np.float64, None),
    "mass": ("kg", np.float64, None),
    "moment_of_inertia": ("kg m^2", np.float64, None),
    "position": ("m", np.float64, 3),
    "velocity": ("m/s", np.float64, 3),
    "angular_velocity": ("rad/s", np.float64, 3),
    "force": ("N", np.float64, 3),
    "torque": ("N m", np.float64, 3),
}
CONTACT_DATASETS = {
    "first": ("1", np.uint64, None),
    "second": ("1", np.uint64, None),
    "wall": ("1", np.int32, None),
    "point": ("m", np.float64, 3),
    "normal": ("1", np.float64, 3),
    "normal_force": ("N", np.float64, 3),
    "tangential_force": ("N", np.float64, 3),
    "overlap": ("m", np.float64, None),
    "start_offset": ("m", np.float64, None),
}
WALLS = 5
WALL_DATASETS = {name: (unit, np.float64, 3) for name, unit in (
    ("reference", "m"), ("velocity", "m/s"), ("angular_velocity", "rad/s"), ("body_x", "1"), ("body_y", "1"),
    ("body_z", "1"), ("force", "N"), ("torque", "N m"))}


class Hdf5Layout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_hdf5_"))
        # A class cleanup also runs when setUpClass fails (tearDownClass does not).
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {cls.tmp}", file=sys.stderr)
        else:
            cls.addClassCleanup(shutil.rmtree, cls.tmp, ignore_errors=True)
        case = cls.tmp / "packing.yaml"
        case.write_text(CASE)
        cls.out = cls.tmp / "run"
        run = subprocess.run([str(DPMAPP), "run", str(case), "-o", str(cls.out)], capture_output=True, text=True,
                             timeout=300)
        if run.returncode != 0:
            raise AssertionError(f"dpmapp run failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
        cls.stderr = run.stderr
        cls.file = h5py.File(cls.out / "snapshots.h5", "r")
        cls.snapshots = [cls.file["snapshots"][name] for name in sorted(cls.file["snapshots"])]

    @classmethod
    def tearDownClass(cls):
        cls.file.close()

    def check_dataset(self, group, name, unit, dtype, columns, rows):
        self.assertIn(name, group, f"{group.name} lacks {name}")
        d = group[name]
        self.assertEqual(d.dtype, np.dtype(dtype), d.name)
        self.assertEqual(d.shape, (rows,) if columns is None else (rows, columns), d.name)
        self.assertEqual(d.attrs["unit"], unit, d.name)
        self.assertIsInstance(d.attrs["description"], str)
        self.assertTrue(d.attrs["description"], d.name)

    def test_root_attributes_and_time_series(self):
        f = self.file
        self.assertEqual(f.attrs["format"], "dpmapp-snapshots")
        self.assertEqual(int(f.attrs["layout_version"]), 1)
        self.assertRegex(f.attrs["dpmapp_version"], r"^\d+\.\d+\.\d+")
        self.check_dataset(f, "time", "s", np.float64, None, len(self.snapshots))
        self.check_dataset(f, "step", "1", np.int64, None, len(self.snapshots))
        self.assertEqual(f["time"].maxshape, (None,), "/time must be extendible")
        # t = 0, 0.05, ..., 0.3: the last scheduled snapshot is the final state, written once.
        np.testing.assert_allclose(f["time"][:], np.arange(7) * 0.05, atol=1e-9)
        self.assertEqual(list(f["step"][:]), [2500 * k for k in range(7)])
        self.assertEqual(sorted(f["snapshots"]), [f"{k:06d}" for k in range(7)])

    def test_the_case_as_given_and_the_effective_case(self):
        """/case holds the run folder's record of the case byte for byte: the file as given, its format and
        path, and run.yaml (docs/output-layout.md, "The case")."""
        case = self.file["case"]
        for name in ("text", "format", "path", "effective"):
            self.assertIsInstance(case.attrs[name], str, f"/case {name} is a UTF-8 string")
        self.assertEqual(case.attrs["text"], CASE)
        self.assertEqual(case.attrs["format"], "yaml")
        self.assertEqual(case.attrs["path"], str(self.tmp / "packing.yaml"))
        self.assertEqual(case.attrs["effective"], (self.out / "run.yaml").read_text())
        self.assertIn("outside_domain: stop", case.attrs["effective"], "a default the case leaves out")

    def test_every_snapshot_has_the_documented_datasets(self):
        for k, s in enumerate(self.snapshots):
            self.assertEqual(float(s.attrs["time"]), self.file["time"][k])
            self.assertEqual(int(s.attrs["step"]), self.file["step"][k])
            n = s["id"].shape[0]
            self.assertEqual(n, 72)
            for name, (unit, dtype, columns) in PARTICLE_DATASETS.items():
                self.check_dataset(s, name, unit, dtype, columns, n)
            m = s["contacts/first"].shape[0]
            for name, (unit, dtype, columns) in CONTACT_DATASETS.items():
                self.check_dataset(s["contacts"], name, unit, dtype, columns, m)
        self.assertGreater(self.snapshots[-1]["contacts/first"].shape[0], 100, "the packing must have contacts")

    def test_ids_are_unique_and_contacts_name_them(self):
        for s in self.snapshots:
            ids = s["id"][:]
            self.assertEqual(len(np.unique(ids)), len(ids))
            c = s["contacts"]
            wall = c["wall"][:]
            pair = wall < 0
            self.assertTrue(np.isin(c["first"][:], ids).all())
            self.assertTrue(np.isin(c["second"][:][pair], ids).all())
            self.assertTrue((c["second"][:][~pair] == 0).all(), "'second' is 0 for wall contacts")
            self.assertTrue(((wall >= -1) & (wall < WALLS)).all())
            np.testing.assert_allclose(np.linalg.norm(c["normal"][:], axis=1), 1.0, rtol=1e-12)
            self.assertTrue((c["overlap"][:] > 0).all(), "no adhesion: every recorded contact touches")

    def test_positions_match_the_trace_and_the_final_state(self):
        trace = {}
        with open(self.out / "trace.csv") as f:
            for row in trace_rows(f):
                trace[(int(row["step"]), int(row["id"]))] = [float(row[a]) for a in ("x", "y", "z")]
        for s in self.snapshots:
            step = int(s.attrs["step"])
            for i, x in zip(s["id"][:], s["position"][:]):
                self.assertEqual(list(x), trace[(step, int(i))], f"particle {i} at step {step}")
        final = json.loads((self.out / "final_state.json").read_text())
        last = self.snapshots[-1]
        self.assertEqual(int(last.attrs["step"]), final["steps"])
        self.assertEqual(last["id"].shape[0], final["particles"])
        x, m = last["position"][:], last["mass"][:]
        np.testing.assert_allclose(m.sum(), final["mass"], rtol=1e-12)
        np.testing.assert_allclose((m[:, None] * x).sum(axis=0) / m.sum(), final["centre_of_mass"], rtol=1e-12)
        np.testing.assert_array_equal(x.min(axis=0), final["bounding_box"]["min"])
        np.testing.assert_array_equal(x.max(axis=0), final["bounding_box"]["max"])

    def test_values_match_the_trace_and_the_case(self):
        """Velocity, spin, force, torque and radius against the particle trace (another writer, CSV with 17
        significant digits: equal to the bit), and species, radius, mass and the initial state against the case."""
        columns = {"velocity": ("vx", "vy", "vz"), "angular_velocity": ("wx", "wy", "wz"), "force": ("fx", "fy", "fz"),
                   "torque": ("tx", "ty", "tz"), "radius": ("radius",)}
        trace = {}
        with open(self.out / "trace.csv") as f:
            for row in trace_rows(f):
                trace[(int(row["step"]), int(row["id"]))] = {name: [float(row[c]) for c in cols]
                                                             for name, cols in columns.items()}
        glass = 1  # the index of 'glass' in the case's species list (docs/output-layout.md)
        for s in self.snapshots:
            step = int(s.attrs["step"])
            values = {name: s[name][:] for name in columns}
            for k, i in enumerate(s["id"][:]):
                row = trace[(step, int(i))]
                for name in columns:
                    got = np.atleast_1d(values[name][k]).tolist()
                    self.assertEqual(got, row[name], f"{name} of particle {i} at step {step}")
            np.testing.assert_array_equal(s["species"][:], glass)
            r = s["radius"][:]
            self.assertTrue(((r >= 0.4e-3) & (r <= 0.5e-3)).all(), "radius outside the case's uniform 0.4-0.5 mm")
            np.testing.assert_allclose(s["mass"][:], 2500 * 4 / 3 * np.pi * r ** 3, rtol=1e-12)
        # The initial state from the case alone: the lattice spacing (1.05 mm) exceeds every diameter, so at t = 0
        # nothing touches: force = m g, torque and spin zero; random_velocity 0.05 m/s per component, then the
        # mean removed (so each component within 2 x 0.05 m/s, and the mean zero to rounding).
        first = self.snapshots[0]
        self.assertEqual(int(first.attrs["step"]), 0)
        self.assertEqual(first["contacts/first"].shape[0], 0)
        np.testing.assert_allclose(first["force"][:], first["mass"][:][:, None] * GRAVITY, rtol=1e-12, atol=0)
        np.testing.assert_array_equal(first["torque"][:], 0.0)
        np.testing.assert_array_equal(first["angular_velocity"][:], 0.0)
        v = first["velocity"][:]
        self.assertLessEqual(np.abs(v).max(), 0.1)
        self.assertGreater(np.abs(v).max(), 0.01, "the case's random velocities must be there")
        np.testing.assert_allclose(v.mean(axis=0), 0.0, atol=1e-15)
        # Spin and torque later on: the frictional floor turns the beads (else the comparisons above are with 0).
        self.assertGreater(np.abs(self.snapshots[2]["angular_velocity"][:]).max(), 1e-3)
        self.assertGreater(np.abs(self.snapshots[2]["torque"][:]).max(), 0.0)

    def test_particle_forces_are_gravity_plus_their_contact_forces(self):
        for s in self.snapshots:
            ids = s["id"][:]
            index = {int(i): k for k, i in enumerate(ids)}
            expected = s["mass"][:][:, None] * GRAVITY
            c = s["contacts"]
            on_first = c["normal_force"][:] + c["tangential_force"][:]
            for first, second, wall, f in zip(c["first"][:], c["second"][:], c["wall"][:], on_first):
                expected[index[int(first)]] += f
                if wall < 0:
                    expected[index[int(second)]] -= f  # the reaction
            scale = np.abs(s["mass"][:]).max() * 9.81
            np.testing.assert_allclose(s["force"][:], expected, rtol=0, atol=1e-9 * scale,
                                       err_msg=f"snapshot {s.name}")

    def test_species_table_and_moments_of_inertia_match_the_case(self):
        species = self.file["species"]
        self.assertEqual([species[k].attrs["name"] for k in sorted(species)], ["smooth", "glass"])
        for k in sorted(species):
            self.assertEqual(float(species[k].attrs["density"]), 2500.0)
            self.assertEqual(int(species[k].attrs["rigid"]), 0)
        for s in self.snapshots:  # a solid sphere: I = (2/5) m r^2
            r, m = s["radius"][:], s["mass"][:]
            np.testing.assert_allclose(s["moment_of_inertia"][:], 0.4 * m * r * r, rtol=1e-12)
            np.testing.assert_allclose(m, 2500 * 4 / 3 * np.pi * r ** 3, rtol=1e-12)

    def test_wall_state_matches_the_case_and_carries_the_weight(self):
        points = np.array([[0, 0, 0], [0, 0, 0], [5e-3, 0, 0], [0, 0, 0], [0, 5e-3, 0]])  # the case's walls
        for s in self.snapshots:
            w = s["walls"]
            for name, (unit, dtype, columns) in WALL_DATASETS.items():
                self.check_dataset(w, name, unit, dtype, columns, WALLS)
            np.testing.assert_allclose(w["reference"][:], points, atol=1e-15)
            np.testing.assert_array_equal(w["velocity"][:], 0)  # none of them moves
            np.testing.assert_array_equal(w["body_x"][:], np.tile([1.0, 0, 0], (WALLS, 1)))
            np.testing.assert_array_equal(w["body_z"][:], np.tile([0, 0, 1.0], (WALLS, 1)))
        last = self.snapshots[-1]
        weight = last["mass"][:].sum() * 9.81
        # At rest the floor (wall 0) carries the weight: the particles push it down by m g.
        self.assertAlmostEqual(-last["walls/force"][0, 2] / weight, 1.0, delta=0.01)
        # And each wall's force is the reaction to its contacts' forces on the particles.
        c = last["contacts"]
        for k in range(WALLS):
            mine = c["wall"][:] == k
            on_particles = (c["normal_force"][:] + c["tangential_force"][:])[mine].sum(axis=0)
            np.testing.assert_allclose(last["walls/force"][k], -on_particles, atol=1e-9 * weight)

    def test_walls_carry_the_weight_at_rest(self):
        last = self.snapshots[-1]
        speeds = np.linalg.norm(last["velocity"][:], axis=1)
        # At rest next to the ~0.3 m/s of the fall (a bead may still roll slowly on the floor).
        self.assertLess(speeds.max(), 1e-2, "the packing must be at rest for this check")
        c = last["contacts"]
        on_walls = c["wall"][:] >= 0
        support = c["normal_force"][:][on_walls].sum(axis=0)  # on the particles, from the walls
        weight = last["mass"][:].sum() * 9.81
        self.assertAlmostEqual(support[2] / weight, 1.0, delta=0.01)
        # Sideways, the side walls' pushes are balanced by the floor's friction: in total nearly nothing
        # (0.5% of the weight here: what is left of the settling, a bead still rolling and rocking).
        total = (c["normal_force"][:] + c["tangential_force"][:])[on_walls].sum(axis=0)
        self.assertLess(np.hypot(total[0], total[1]), 0.02 * weight)
        self.assertAlmostEqual(total[2] / weight, 1.0, delta=0.01)

    def test_nothing_from_hdf5_on_stderr(self):
        self.assertNotIn("HDF5", self.stderr)

    def test_a_reader_holding_the_file_open_does_not_stop_the_run(self):
        # h5py keeps a shared file lock while the file is open; the run must append regardless.
        folder = self.tmp / "watched"
        proc = subprocess.Popen([str(DPMAPP), "run", str(self.tmp / "packing.yaml"), "-o", str(folder)],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        watcher, seen = None, 0
        while proc.poll() is None:
            try:
                watcher = watcher or h5py.File(folder / "snapshots.h5", "r")
                seen = len(watcher["time"])  # what was complete when it was opened
            except (OSError, KeyError):
                watcher = None  # not there yet, or caught in the middle of a write: try again
            time.sleep(0.001)
        # The run takes seconds and the file exists from step 0: never opening it is a failure of the test (it
        # used to be skipped, which hid it).
        self.assertIsNotNone(watcher, "the run ended before the file could be opened")
        _, err = proc.communicate(timeout=60)
        watcher.close()
        self.assertEqual(proc.returncode, 0, err)
        self.assertLess(seen, 7, "the reader must have held the file while snapshots were written")
        with h5py.File(folder / "snapshots.h5", "r") as f:
            self.assertEqual(len(f["time"]), 7)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
