#!/usr/bin/env python3
"""Every column of every CSV output carries its SI unit in its header cell, `name [unit]` (docs/output-layout.md,
"CSV").

The CSV outputs are found in the executable's own schema (`dpmapp schema`: every output type whose default
`file` ends in .csv), so that a CSV output added later is checked too. One short run declares them all; each
file's header must be `name [unit]` cells, with names unique and units among the SI spellings the HDF5 output
uses; every row has one value per column; and each unit is the one docs/output-layout.md gives, which the
Python reader keeps as its fallback table (python/dpmapp/csv_units.py).

Usage: test_csv_units.py <path to dpmapp> <source dir>   (run with the project's .venv python: numpy)
"""
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
sys.path.insert(0, str(ROOT / "python"))
from dpmapp.csv_units import DOCUMENTED_UNITS  # noqa: E402

HEADER_CELL = re.compile(r"^(?P<name>[a-z][a-z0-9_]*) \[(?P<unit>[^\[\]]+)\]$")
SI_UNITS = {"1", "s", "m", "m/s", "rad/s", "N", "N m", "J", "kg", "kg/s", "Pa"}

CASE = """simulation: {end_time: 0.002 s, time_step: 1e-5 s, gravity: [0, 0, -9.81],
             domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}
species: [{name: glass, density: 2500}]
contact_laws: [{normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 1e-3}}]
particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.0012], radius: 1 mm, angular_velocity: [0, 0, 3]}
walls: [{type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}]
measurements:
  - {name: ke, type: kinetic_energy}
  - {name: floor_force, type: wall_force, wall: 0, component: z}
  - {name: n, type: count}
  - {name: floor_torque, type: wall_torque, wall: 0, component: x}
  - {name: stored, type: elastic_energy}
  - {name: pressure, type: stress, component: zz, region: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}
  - {name: flux, type: mass_flux, point: [0, 0, 0.001], normal: [0, 0, 1]}
  - {name: front, type: front_position, component: z, bin_axis: x, bin_width: 2 mm}
  - {name: vz, type: mean_velocity, component: z}
outputs:
"""
# The measurement_series' columns are the case's measurements, with each type's unit (protocol/measurements.cpp).
MEASURED = {"ke": "J", "floor_force": "N", "n": "1", "floor_torque": "N m", "stored": "J", "pressure": "Pa",
            "flux": "kg/s", "front": "m", "vz": "m/s"}


def csv_output_types():
    schema = json.loads(subprocess.run([str(DPMAPP), "schema"], capture_output=True, text=True, check=True).stdout)
    types = {}
    for name, definition in schema["$defs"].items():
        if name.startswith("output."):
            default = definition.get("properties", {}).get("file", {}).get("default", "")
            if str(default).endswith(".csv"):
                types[name[len("output."):]] = default
    return types


class CsvUnits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_csv_units_"))
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {cls.tmp}", file=sys.stderr)
        else:
            cls.addClassCleanup(shutil.rmtree, cls.tmp, ignore_errors=True)
        cls.types = csv_output_types()
        case = cls.tmp / "csv.yaml"
        case.write_text(CASE + "".join(f"  - {{type: {t}, every_steps: 50}}\n" for t in cls.types))
        cls.out = cls.tmp / "run"
        run = subprocess.run([str(DPMAPP), "run", str(case), "-o", str(cls.out)], capture_output=True, text=True,
                             timeout=120)
        if run.returncode != 0:
            raise AssertionError(f"dpmapp run failed ({run.returncode}):\n{run.stdout}\n{run.stderr}")

    def test_the_schema_names_the_three_csv_outputs(self):
        # If this fails a CSV output was added or renamed: the rest of the test covers it already.
        self.assertEqual(set(self.types), {"particle_trace", "energy_series", "energy_balance", "measurement_series"})

    def test_every_column_has_its_si_unit(self):
        for output, file in self.types.items():
            with self.subTest(output=output):
                lines = (self.out / file).read_text().splitlines()
                cells = lines[0].split(",")
                parsed = [HEADER_CELL.match(cell) for cell in cells]
                for cell, match in zip(cells, parsed):
                    self.assertIsNotNone(match, f"{file}: header cell {cell!r} is not 'name [unit]'")
                    self.assertIn(match["unit"], SI_UNITS, f"{file}: {cell!r}")
                names = [m["name"] for m in parsed]
                self.assertEqual(len(set(names)), len(names), f"{file}: a column name twice")
                self.assertEqual(names[:2], ["step", "time"])
                self.assertEqual(parsed[1]["unit"], "s")
                self.assertGreater(len(lines), 2, f"{file}: rows")
                for row in lines[1:]:
                    self.assertEqual(len(row.split(",")), len(cells), f"{file}: {row}")
                documented = {**DOCUMENTED_UNITS, **MEASURED} if output == "measurement_series" else DOCUMENTED_UNITS
                for m in parsed:
                    self.assertEqual(m["unit"], documented.get(m["name"]),
                                     f"{file}: {m['name']} [{m['unit']}] against docs/output-layout.md")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
