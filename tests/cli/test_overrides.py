#!/usr/bin/env python3
"""Command-line overrides: `dpmapp run CASE --set KEY=VALUE` (issue 12, item 9).

The physics check is free fall, which velocity Verlet integrates exactly at constant gravity:
z(t) = z0 - g t^2 / 2 at the run's final time. Overriding the gravity and the end time must move the final
centre of mass to that value for the overridden g and t (and not for the file's), in a fresh run and after a
stop and resume (the overrides are kept in the checkpoint). Bad overrides are refused with a message naming the
override, exit code 2.
Usage: test_overrides.py <path to dpmapp> <source dir>
"""
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
Z0, DT = 0.5, 1e-4
FALL = f"""simulation:
  name: fall
  end_time: 0.2 s
  time_step: {DT} s
  domain: {{min: [-1, -1, -1], max: [1, 1, 1]}}
  gravity: [0, 0, -9.81]
species:
  - {{name: g, density: 2500}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, stiffness: 1, damping: 0}}
particles:
  - {{type: particle, species: g, position: [0, 0, {Z0}], radius: 1 mm}}
stages:
  - type: final_state
"""


def dpmapp(*args):
    return subprocess.run([str(DPMAPP), *map(str, args)], capture_output=True, text=True, timeout=300)


class Overrides(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_overrides_"))
        self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)
        self.case = self.tmp / "fall.yaml"
        self.case.write_text(FALL)

    def assertFreeFall(self, folder, g, end_time):
        final = json.loads((folder / "final_state.json").read_text())
        t = final["time"]
        self.assertAlmostEqual(t, end_time, delta=DT)  # the run ends within a step of the (overridden) end time
        self.assertAlmostEqual(final["centre_of_mass"][2], Z0 - 0.5 * g * t * t, delta=1e-12)

    def test_overrides_change_the_run_and_are_recorded(self):
        folder = self.tmp / "run"
        r = dpmapp("run", self.case, "-o", folder, "--set", "simulation.gravity=[0, 0, -5]",
                   "--set", "simulation.end_time=0.1s")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFreeFall(folder, 5.0, 0.1)
        self.assertEqual((folder / "case.yaml").read_text(), FALL)  # the file as given
        run_yaml = (folder / "run.yaml").read_text()
        self.assertIn("# with --set simulation.gravity=[0, 0, -5]\n", run_yaml)
        self.assertIn("end_time: 0.1s", run_yaml)

    def test_a_later_override_wins_and_items_are_selected_by_name(self):
        folder = self.tmp / "run"
        r = dpmapp("run", self.case, "-o", folder, "--set", "simulation.end_time=0.3s",
                   "--set", "simulation.end_time=0.05s", "--set", "species[g].density=1000 kg/m^3")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFreeFall(folder, 9.81, 0.05)
        self.assertIn("density: 1000 kg/m^3", (folder / "run.yaml").read_text())

    def test_resume_keeps_the_overrides(self):
        folder = self.tmp / "run"
        r = dpmapp("run", self.case, "-o", folder, "--steps", 300, "--set", "simulation.gravity=[0, 0, -2]")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        r = dpmapp("resume", folder)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFreeFall(folder, 2.0, 0.2)

    def test_restart_may_override_the_end_time_but_not_the_physics(self):
        folder = self.tmp / "run"
        self.assertEqual(dpmapp("run", self.case, "-o", folder).returncode, 0)
        checkpoint = sorted((folder / "checkpoints").glob("*.dpmckpt"))[-1]
        refused = dpmapp("run", self.case, "--restart", checkpoint, "--set", "simulation.end_time=0.3s",
                         "--set", "simulation.gravity=[0, 0, -1]")
        self.assertEqual(refused.returncode, 2, refused.stdout + refused.stderr)
        self.assertIn("--set simulation.gravity=[0, 0, -1]: error: 'simulation.gravity", refused.stderr)
        self.assertIn("differs from the case the checkpoint was written with", refused.stderr)
        r = dpmapp("run", self.case, "--restart", checkpoint, "--set", "simulation.end_time=0.3s")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertFreeFall(folder, 9.81, 0.3)
        history = list((folder / "case_history").iterdir())
        self.assertEqual(len(history), 1)
        self.assertTrue(history[0].read_text().startswith("# with --set simulation.end_time=0.3s\n"))

    def test_bad_overrides_name_themselves(self):
        for override, message in [
            ("simulation.end_tim=2s", "did you mean 'end_time'?"),
            ("species[3].density=1", "'species' has 1 items (0 to 0); there is no item [3]"),
            ("species[sand].density=1", "no item of 'species' has the name 'sand'"),
            ("simulation.end_time", "an override is KEY=VALUE"),
            ("simulation.end_time=", "no value after '='"),
            ("simulation..end_time=1s", "expected a key at character 12"),
            ("simulation.end_time=[1", "is not valid YAML"),
            ("simulation.name.x=1", "'simulation.name' is 'fall', not a section"),
            ("simulation.end_time=-1s", "out of range"),
        ]:
            with self.subTest(override=override):
                r = dpmapp("check", self.case, "--set", override)
                self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
                self.assertIn(f"--set {override}: error: ", r.stderr)
                self.assertIn(message, r.stderr)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
