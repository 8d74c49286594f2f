#!/usr/bin/env python3
"""The Python reader (python/dpmapp) on a real run, checked against sources other than the reader itself.

`dpmapp run` runs a small case written here: one glass bead in free flight far from everything, and two beads
(one steel) set on a floor, with an 'hdf5' output, an 'energy_series', a 'particle_trace' under a name of its
own (bead_trace.dat) and a 'vtk' output. The reader opens the folder, and what it returns is compared with
- the case file: the initial positions, radii, velocities and species of the three particles, their masses
  (density x 4/3 pi r^3), and the snapshot times and steps of the outputs' schedule;
- summary.json (read with json, not by the reader): status and particle count;
- physics: the free-flying bead's velocity v0 + g t and position x0 + v0 t + g t^2 / 2 at every snapshot
  (velocity Verlet is exact for a constant force, so to round-off);
- the energy series against the snapshots: translational energy = sum of m |v|^2 / 2 at the same steps;
- the particle trace (another writer of the same state) against the snapshots: equal to the bit;
- the units the documentation gives (docs/output-layout.md), for the HDF5 datasets and the CSV columns;
- the CSV headers with their units ('time [s]'), as the writers write them, and a header written here with a
  unit the documentation does not give (the header's own wins);
- the case recorded in the HDF5 file (/case) against the case file and run.yaml.
And the errors: a folder that is not a run folder, an unknown output name (the message lists the names
there are), a foreign HDF5 file; and the ParaView script's choice of files (without ParaView).

Usage: test_python_reader.py <path to dpmapp> <source dir>   (run with the project's .venv python)
"""
import importlib.util
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
sys.path.insert(0, str(ROOT / "python"))  # the reader of this source tree, not an installed copy
import dpmapp  # noqa: E402

GRAVITY = np.array([0.0, 0.0, -9.81])
TIME_STEP = 1e-5
INTERVAL = 0.01
END_TIME = 0.1
DENSITY = {"glass": 2500.0, "steel": 7800.0}
SPECIES_INDEX = {"glass": 0, "steel": 1}  # their order in the case's species list
# The particles of the case, in metres and m/s. The first flies freely: it starts 0.5 m above the floor and
# rises 5 cm at most, far from the others (at x, y = 0.05 m against 0.01, 0.02 m).
FREE = {"species": "glass", "position": [0.05, 0.05, 0.5], "radius": 0.001, "velocity": [0.3, 0.0, 1.0]}
PARTICLES = [
    FREE,
    {"species": "steel", "position": [0.01, 0.01, 0.002], "radius": 0.002, "velocity": [0.0, 0.0, 0.0]},
    {"species": "glass", "position": [0.01, 0.02, 0.0015], "radius": 0.0015, "velocity": [0.0, 0.0, 0.0]},
]


def case_text():
    particles = "\n".join(
        f"  - {{type: particle, species: {p['species']}, position: {p['position']}, radius: {p['radius']}, "
        f"velocity: {p['velocity']}}}" for p in PARTICLES)
    return f"""simulation:
  name: reader
  end_time: {END_TIME} s
  time_step: {TIME_STEP} s
  gravity: [0, 0, -9.81]
  domain: {{min: [0, 0, 0], max: [0.1, 0.1, 0.6]}}
species:
  - {{name: glass, density: {DENSITY['glass']}}}
  - {{name: steel, density: {DENSITY['steel']}}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, stiffness: 1000, damping: 2e-3}}
particles:
{particles}
walls:
  - {{type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1]}}
outputs:
  - {{type: hdf5, interval: {INTERVAL} s}}
  - {{type: energy_series, interval: {INTERVAL} s}}
  - {{type: particle_trace, interval: {INTERVAL} s, file: bead_trace.dat}}
  - {{type: vtk, interval: 0.05 s}}
"""


# docs/output-layout.md, "Particle datasets" and "Contact datasets": the unit of each.
PARTICLE_UNITS = {"id": "1", "species": "1", "radius": "m", "mass": "kg", "moment_of_inertia": "kg m^2",
                  "position": "m", "velocity": "m/s", "angular_velocity": "rad/s", "force": "N", "torque": "N m"}
WALL_UNITS = {"reference": "m", "velocity": "m/s", "angular_velocity": "rad/s", "body_x": "1", "body_y": "1",
              "body_z": "1", "force": "N", "torque": "N m"}
CONTACT_UNITS = {"first": "1", "second": "1", "wall": "1", "point": "m", "normal": "1", "normal_force": "N",
                 "tangential_force": "N", "overlap": "m", "start_offset": "m"}
# docs/output-layout.md, "CSV": energy_series columns.
ENERGY_UNITS = {"step": "1", "time": "s", "translational_energy": "J", "rotational_energy": "J", "contacts": "1",
                "particles": "1", "candidate_pairs": "1"}


class PythonReader(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_pyreader_"))
        # A class cleanup also runs when setUpClass fails (tearDownClass does not).
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {cls.tmp}", file=sys.stderr)
        else:
            cls.addClassCleanup(shutil.rmtree, cls.tmp, ignore_errors=True)
        cls.case = case_text()
        (cls.tmp / "reader.yaml").write_text(cls.case)
        cls.folder = cls.tmp / "run"
        run = subprocess.run([str(DPMAPP), "run", str(cls.tmp / "reader.yaml"), "-o", str(cls.folder)],
                             capture_output=True, text=True, timeout=300)
        if run.returncode != 0:
            raise AssertionError(f"dpmapp run failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")
        cls.opened = dpmapp.open_run(cls.folder)
        cls.snapshots = list(cls.opened.snapshots())

    def row_of(self, snapshot, particle):
        """The row of a case particle in the first snapshot, found by its position in the case."""
        matches = np.flatnonzero(np.all(snapshot.position == np.array(particle["position"]), axis=1))
        self.assertEqual(len(matches), 1, f"exactly one particle at {particle['position']}")
        return matches[0]

    def test_a_snapshot_written_as_a_table_starts_a_run_where_it_left_off(self):
        """write_particle_table + from_file: a run started from the last snapshot's table has, at its own first
        snapshot (t = 0), every particle exactly where and as fast as the table says (shortest round trip of a
        double through repr: exact)."""
        last = self.snapshots[-1]
        table = self.tmp / "packing.csv"
        self.assertEqual(dpmapp.write_particle_table(last, table), len(last))
        restart = self.case.split("particles:")[0] + (
            "particles:\n  - {type: from_file, file: packing.csv}\nwalls:" + self.case.split("walls:")[1])
        (self.tmp / "again.yaml").write_text(restart)
        run = subprocess.run([str(DPMAPP), "run", str(self.tmp / "again.yaml"), "-o", str(self.tmp / "again"),
                              "--steps", "1"], capture_output=True, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        first = next(iter(dpmapp.open_run(self.tmp / "again").snapshots()))
        order = np.argsort(first.id)  # the new run numbers its particles in the table's order (the rows of `last`)
        for name in ("position", "velocity", "angular_velocity", "radius", "species", "mass"):
            np.testing.assert_array_equal(np.asarray(getattr(first, name))[order], np.asarray(getattr(last, name)), name)

    def test_summary_and_case_are_the_files(self):
        self.assertEqual(self.opened.summary, json.loads((self.folder / "summary.json").read_text()))
        self.assertEqual(self.opened.summary["status"], "complete")
        self.assertEqual(self.opened.summary["particles"]["now"], len(PARTICLES))
        self.assertEqual(self.opened.case_text, self.case)
        self.assertEqual(self.opened.case_file.name, "case.yaml")
        # run.yaml has every default written out: the hdf5 output's file name, which the case leaves out.
        self.assertEqual(self.opened.effective_case["outputs"][0], {"type": "hdf5", "interval": f"{INTERVAL} s",
                                                                 "file": "particles.h5", "contacts": True})

    def test_snapshot_file_records_the_case(self):
        """The HDF5 file's /case, through the reader: the case as given and its effective case, the same as the
        run folder's files (read here without the reader)."""
        snaps = self.opened.snapshots()
        self.assertEqual(snaps.case_text, self.case)
        self.assertEqual(snaps.case_format, "yaml")
        self.assertEqual(snaps.case_path, str(self.tmp / "reader.yaml"))
        self.assertEqual(snaps.effective_case_text, (self.folder / "run.yaml").read_text())
        self.assertEqual(snaps.effective_case["outputs"][0]["file"], "particles.h5", "a default, written out")
        # A file without /case (one written before it was recorded): None, not an error.
        bare = self.tmp / "bare.h5"
        with h5py.File(bare, "w") as f:
            f.attrs["format"], f.attrs["layout_version"] = "dpmapp-snapshots", 1
            f["time"], f["step"] = np.zeros(0), np.zeros(0, dtype=np.int64)
        old = dpmapp.SnapshotFile(bare)
        self.assertIsNone(old.case_text)
        self.assertIsNone(old.effective_case)

    def test_csv_headers_carry_their_units(self):
        """The writers put each column's unit into its header cell ('time [s]'): the reader's units come from
        the file, and they are the documented ones."""
        header = (self.folder / "energy.csv").read_text().splitlines()[0]
        self.assertEqual(header, ",".join(f"{name} [{unit}]" for name, unit in ENERGY_UNITS.items()))
        self.assertEqual(dpmapp.read_series(self.folder / "energy.csv").units, ENERGY_UNITS)

    def test_outputs_are_listed_by_name(self):
        self.assertEqual(self.opened.snapshot_names, ["particles"])
        # bead_trace.dat: a name without the default's extension, found through run.yaml.
        self.assertEqual(self.opened.series_names, ["bead_trace", "energy"])
        self.assertEqual(self.opened.snapshots("particles.h5").path, self.opened.snapshots("particles").path)

    def test_without_pyyaml_outputs_are_found_by_extension(self):
        saved = sys.modules.get("yaml")
        sys.modules["yaml"] = None  # makes `import yaml` raise ImportError
        try:
            with self.assertRaisesRegex(ImportError, "needs pyyaml"):
                self.opened.effective_case
            self.assertEqual(self.opened.series_names, ["energy"])
            self.assertEqual(self.opened.snapshot_names, ["particles"])
        finally:
            if saved is None:
                del sys.modules["yaml"]
            else:
                sys.modules["yaml"] = saved

    def test_snapshot_times_follow_the_schedule(self):
        snaps = self.opened.snapshots()
        count = round(END_TIME / INTERVAL) + 1  # t = 0 and every interval up to the end, the end once
        self.assertEqual(len(snaps), count)
        np.testing.assert_allclose(snaps.times, INTERVAL * np.arange(count), rtol=0, atol=TIME_STEP / 2)
        self.assertEqual(snaps.steps.tolist(), [round(k * INTERVAL / TIME_STEP) for k in range(count)])
        self.assertEqual([s.index for s in self.snapshots], list(range(count)))
        self.assertEqual([s.time for s in self.snapshots], snaps.times.tolist())
        self.assertEqual([s.step for s in self.snapshots], snaps.steps.tolist())
        self.assertEqual(self.opened.snapshot(-1).step, snaps.steps[-1])
        self.assertEqual([len(s) for s in self.snapshots], [len(PARTICLES)] * count)
        with self.assertRaises(IndexError):
            snaps[count]

    def test_first_snapshot_is_the_case(self):
        first = self.snapshots[0]
        self.assertEqual(first.id.dtype, np.uint64)
        self.assertEqual(len(np.unique(first.id)), len(PARTICLES))
        for p in PARTICLES:
            k = self.row_of(first, p)
            self.assertEqual(first.radius[k], p["radius"])
            self.assertEqual(first.species[k], SPECIES_INDEX[p["species"]])
            np.testing.assert_array_equal(first.velocity[k], p["velocity"])
            np.testing.assert_allclose(first.mass[k], DENSITY[p["species"]] * 4 / 3 * math.pi * p["radius"] ** 3,
                                       rtol=1e-12)
        self.assertEqual(first.position.shape, (len(PARTICLES), 3))
        self.assertIs(first["position"], first.position)

    def test_free_flight_is_v0_plus_g_t(self):
        particle_id = self.snapshots[0].id[self.row_of(self.snapshots[0], FREE)]
        x0, v0 = np.array(FREE["position"]), np.array(FREE["velocity"])
        for s in self.snapshots:
            (k,) = np.flatnonzero(s.id == particle_id)
            t = s.time
            # Round-off only: an integrator error of order dt would be g t dt / 2 ~ 5e-6 m.
            np.testing.assert_allclose(s.velocity[k], v0 + GRAVITY * t, rtol=0, atol=1e-11, err_msg=f"t = {t}")
            np.testing.assert_allclose(s.position[k], x0 + v0 * t + GRAVITY * t ** 2 / 2, rtol=0, atol=1e-11,
                                       err_msg=f"t = {t}")
            np.testing.assert_array_equal(s.angular_velocity[k], 0.0)
            np.testing.assert_allclose(s.force[k], s.mass[k] * GRAVITY, rtol=1e-12)

    def test_units_are_the_documented_ones(self):
        for s in self.snapshots:
            self.assertEqual(s.units, PARTICLE_UNITS)
            self.assertEqual(s.contacts.units, CONTACT_UNITS)
            self.assertEqual(s.walls.units, WALL_UNITS)
            self.assertTrue(all(s.descriptions.values()), "every dataset has a description")
        self.assertEqual(self.opened.snapshots().time_unit, "s")
        self.assertEqual(self.opened.series("energy").units, ENERGY_UNITS)

    def test_the_beads_on_the_floor_touch_it(self):
        last = self.snapshots[-1]
        c = last.contacts
        self.assertGreaterEqual(len(c), 2, "both beads on the floor must touch it")
        self.assertTrue((c.wall == 0).all(), "only the floor is there to touch")
        free_id = self.snapshots[0].id[self.row_of(self.snapshots[0], FREE)]
        self.assertNotIn(free_id, c.first)

    def test_energy_series_is_the_snapshots_kinetic_energy(self):
        energy = self.opened.series("energy")
        self.assertEqual(energy.columns, list(ENERGY_UNITS))
        self.assertEqual(energy["step"].dtype, np.int64)
        row_of_step = {int(step): k for k, step in enumerate(energy["step"])}
        for s in self.snapshots:
            k = row_of_step[s.step]
            self.assertEqual(energy["time"][k], s.time)
            self.assertEqual(energy["particles"][k], len(s))
            kinetic = 0.5 * (s.mass * (s.velocity ** 2).sum(axis=1)).sum()
            self.assertGreater(kinetic, 0.0)
            np.testing.assert_allclose(energy["translational_energy"][k], kinetic, rtol=1e-12, err_msg=f"t = {s.time}")

    def test_trace_is_the_snapshots(self):
        # Another writer of the same state: the particle trace (CSV, 17 digits) equals the HDF5 data to the bit.
        trace = self.opened.series("bead_trace")
        self.assertEqual(trace.units["vz"], "m/s")
        self.assertEqual(trace["id"].dtype, np.int64)
        for s in self.snapshots:
            rows = np.flatnonzero(trace["step"] == s.step)
            self.assertEqual(len(rows), len(s))
            for r in rows:
                (k,) = np.flatnonzero(s.id == trace["id"][r])
                for columns, name in ((("x", "y", "z"), "position"), (("vx", "vy", "vz"), "velocity"),
                                      (("fx", "fy", "fz"), "force")):
                    self.assertEqual([trace[c][r] for c in columns], s[name][k].tolist(), f"{name} at {s.step}")
                self.assertEqual(trace["radius"][r], s.radius[k])

    def test_units_in_a_csv_header_take_precedence(self):
        # Units in brackets, as the writers put them. A unit the documentation does not give (kJ)
        # shows that the header's own is used; a last line without its newline (killed mid-write) is left out.
        folder = self.tmp / "units_in_header"
        folder.mkdir()
        path = folder / "energy.csv"
        path.write_text("step,time [s],translational_energy [kJ], speed [ m/s ],note\n"
                        "0,0,1.5,2,7\n10,0.25,2.5,3,8\n20,0.5,3.")
        series = dpmapp.read_series(path)
        self.assertEqual(series.columns, ["step", "time", "translational_energy", "speed", "note"])
        self.assertEqual(series.units, {"step": "1", "time": "s", "translational_energy": "kJ", "speed": "m/s",
                                        "note": None})
        self.assertEqual(series["step"].tolist(), [0, 10])
        self.assertEqual(series["time"].tolist(), [0.0, 0.25])
        self.assertEqual(series["translational_energy"].dtype, np.float64)
        self.assertEqual(len(series), 2)

    def test_errors_say_what_is_wrong(self):
        with self.assertRaisesRegex(dpmapp.NotARunFolderError, "is not a folder"):
            dpmapp.open_run(self.tmp / "missing")
        with self.assertRaisesRegex(dpmapp.NotARunFolderError, "no run.yaml"):
            dpmapp.open_run(self.tmp)
        with self.assertRaisesRegex(dpmapp.UnknownOutputError, r"no CSV series named 'energi'; it has: 'bead_trace', 'energy'"):
            self.opened.series("energi")
        with self.assertRaisesRegex(dpmapp.UnknownOutputError, r"'snapshots'.*it has: 'particles'"):
            self.opened.snapshots("snapshots")
        with self.assertRaisesRegex(AttributeError, "datasets: .*position"):
            self.snapshots[0].positions
        # A folder with two HDF5 files, one not dpmapp's: no default, and the foreign one is refused.
        other = self.tmp / "foreign"
        other.mkdir()
        shutil.copy(self.folder / "run.yaml", other)
        shutil.copy(self.folder / "particles.h5", other)
        with h5py.File(other / "foreign.h5", "w") as f:
            f["x"] = [1, 2, 3]
        foreign = dpmapp.open_run(other)
        with self.assertRaisesRegex(dpmapp.UnknownOutputError, "2 HDF5 snapshot outputs, so name one; it has: "
                                                               "'foreign', 'particles'"):
            foreign.snapshots()
        with self.assertRaisesRegex(dpmapp.UnreadableOutputError, "foreign.h5 is not a dpmapp snapshot file"):
            foreign.snapshots("foreign")
        with self.assertRaisesRegex(FileNotFoundError, "summary.json does not exist yet"):
            foreign.summary

    def test_paraview_script_picks_the_run_files(self):
        # Only the script's file choice: showing them needs pvpython (the paraview_show test, where CMake finds it).
        spec = importlib.util.spec_from_file_location("paraview_show", ROOT / "python/dpmapp/paraview_show.py")
        script = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(script)
        self.assertEqual(script.find_series(self.folder),
                         {"particles": self.folder / "particles.pvd", "walls": self.folder / "walls.pvd"})
        with self.assertRaisesRegex(ValueError, "not a dpmapp run folder"):
            script.find_series(self.tmp)
        no_vtk = self.tmp / "no_vtk"
        no_vtk.mkdir()
        shutil.copy(self.folder / "run.yaml", no_vtk)
        with self.assertRaisesRegex(ValueError, "needs a 'vtk' output"):
            script.find_series(no_vtk)
        self.assertEqual(script.pick_time([0.0, 0.05, 0.1], None), 0.1)
        self.assertEqual(script.pick_time([0.0, 0.05, 0.1], 0.06), 0.05)
        self.assertEqual(script.pick_time([], None), None)
        self.assertEqual(script.time_values((0, 0.5)), [0.0, 0.5])
        self.assertEqual(script.time_values(0.5), [0.5])
        self.assertEqual(script.time_values(None), [])
        args = script.parse_arguments([str(self.folder), "--screenshot", "x.png", "--time", "0.05"])
        self.assertEqual((args.run_folder, args.screenshot, args.time), (self.folder, pathlib.Path("x.png"), 0.05))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
