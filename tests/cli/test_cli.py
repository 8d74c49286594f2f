#!/usr/bin/env python3
"""The command-line contract of dpmapp: subcommands, exit codes, outputs, and no lost data.

Exit codes: 0 success, 1 the run failed, 2 the case is invalid, 64 usage error.
Usage: test_cli.py <path to dpmapp> <source dir>
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()

TINY = """simulation:
  end_time: 2 ms
  domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
  gravity: [0, 0, -9.81]
  TIME_STEP
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2500, damping: 5e-3}
particles:
  - {type: particle, species: g, radius: 0.5 mm, position: [2.5 mm, 2.5 mm, 0.6 mm], velocity: [0, 0, -0.5]}
walls:
  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}
outputs:
  - {type: vtk, every_steps: 100}
stages:
  - {type: final_state}
"""


def dpmapp(*args, cwd=None):
    return subprocess.run([str(DPMAPP), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=120)


class Cli(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_cli_"))
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {self.tmp}", file=sys.stderr)
        else:
            self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def write_case(self, time_step=""):
        case = self.tmp / "tiny.yaml"
        case.write_text(TINY.replace("TIME_STEP", time_step))
        return case

    def test_convert_keeps_numbers_beyond_range_as_text(self):
        # A count past 64 bits and a real past a double: convert must print JSON, never abort.
        case = self.tmp / "huge.yaml"
        case.write_text("simulation: {end_time: 1e999, seed: 99999999999999999999999}\nspecies: [{name: g, density: 12}]\n")
        run = dpmapp("convert", case)
        self.assertEqual(run.returncode, 0, run.stderr)
        tree = json.loads(run.stdout)
        self.assertEqual(tree["simulation"]["end_time"], "1e999")
        self.assertAlmostEqual(tree["simulation"]["seed"] / 1e23, 1.0, places=12)  # past 64 bits: a double
        self.assertEqual(tree["species"][0]["density"], 12)
        overflow = dpmapp("convert", ROOT / "tests/bad_cases/out_of_range_count_overflow.yaml")
        self.assertEqual(overflow.returncode, 0, overflow.stderr)
        json.loads(overflow.stdout)

    def test_version_names_the_release_and_the_revision(self):
        run = dpmapp("--version")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertRegex(run.stdout.strip(), r"^dpmapp \d+\.\d+\.\d+ \(git [0-9a-f]{7,}|unknown\)$")
        self.assertIn("Usage: dpmapp", dpmapp("--help").stdout)

    def test_doc_documents_the_top_level_sections_and_suggests_names(self):
        species = dpmapp("doc", "species")
        self.assertEqual(species.returncode, 0, species.stderr)
        self.assertIn("density", species.stdout)
        simulation = dpmapp("doc", "simulation")
        self.assertIn("end_time", simulation.stdout)
        self.assertIn("outside_domain", simulation.stdout)
        walls = dpmapp("doc", "walls")  # a list of components: the kind's reference
        self.assertEqual(walls.returncode, 0, walls.stderr)
        self.assertIn("plane", walls.stdout)
        typo = dpmapp("doc", "specis")
        self.assertEqual(typo.returncode, 64)
        self.assertIn("did you mean 'species'", typo.stderr)
        self.assertIn("did you mean 'plane'", dpmapp("doc", "wall", "plne").stderr)
        self.assertEqual(dpmapp("doc", "simulation", "x").returncode, 64)

    def test_yaml_merge_keys_copy_the_anchored_map(self):
        case = self.tmp / "merge.yaml"
        case.write_text(TINY.replace("TIME_STEP", "").replace(
            "species:\n  - {name: g, density: 2500}",
            "species:\n  - &glass {name: g, density: 2500}\n  - <<: *glass\n    name: h"))
        run = dpmapp("check", case)
        self.assertEqual(run.returncode, 0, run.stderr)
        effective = self.tmp / "merged"
        self.assertEqual(dpmapp("run", case, "-o", effective).returncode, 0)
        text = (effective / "run.yaml").read_text()
        self.assertRegex(text, r"name: h\n\s+density: 2500")  # the merged key, written out
        bad = self.tmp / "bad_merge.yaml"
        bad.write_text(TINY.replace("TIME_STEP", "").replace("  - {name: g, density: 2500}",
                                                               "  - {name: g, density: 2500, <<: 3}"))
        run = dpmapp("check", bad)
        self.assertEqual(run.returncode, 2)
        self.assertIn("the merge key '<<' takes a map", run.stderr)

    def test_schema_is_json_and_matches_committed_copy(self):
        run = dpmapp("schema")
        self.assertEqual(run.returncode, 0)
        self.assertEqual(json.loads(run.stdout), json.loads((ROOT / "schema/case.schema.json").read_text()))

    def test_usage_errors_exit_64(self):
        self.assertEqual(dpmapp("frobnicate").returncode, 64)
        self.assertEqual(dpmapp("doc", "no_such_kind").returncode, 64)
        self.assertEqual(dpmapp("--help").returncode, 0)

    def test_doc_and_list_come_from_the_registry(self):
        self.assertIn("plane", dpmapp("list").stdout)
        doc = dpmapp("doc", "wall", "plane").stdout
        self.assertIn("normal", doc)
        self.assertIn("may vary in time", doc)

    def test_run_writes_outputs_and_says_where(self):
        case = self.write_case()
        run = dpmapp("run", case, "-o", self.tmp / "out")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn(str(self.tmp / "out"), run.stdout)
        self.assertTrue((self.tmp / "out/particles.pvd").exists())
        state = json.loads((self.tmp / "out/final_state.json").read_text())
        self.assertEqual(state["particles"], 1)

    def test_case_file_alone_means_run(self):
        case = self.write_case()
        run = dpmapp(case, "-o", self.tmp / "short")
        self.assertEqual(run.returncode, 0, run.stderr)

    def test_existing_output_folder_is_not_overwritten(self):
        case = self.write_case()
        self.assertEqual(dpmapp("run", case, "-o", self.tmp / "out").returncode, 0)
        marker = self.tmp / "out/keep.txt"
        marker.write_text("data")
        again = dpmapp("run", case, "-o", self.tmp / "out")
        self.assertEqual(again.returncode, 64)
        self.assertIn("--overwrite", again.stderr)
        self.assertTrue(marker.exists(), "a refused run must not touch the old results")
        self.assertEqual(dpmapp("run", case, "-o", self.tmp / "out", "--overwrite").returncode, 0)

    def test_invalid_case_exits_2_before_running(self):
        case = self.write_case("time_step: 1e-3")  # far above t_c/10
        run = dpmapp("run", case, "-o", self.tmp / "never")
        self.assertEqual(run.returncode, 2)
        self.assertIn("tiny.yaml:5:14: error: time step 0.001 s is too large", run.stderr)
        self.assertFalse((self.tmp / "never").exists())

    def test_blow_up_stops_with_exit_1_naming_the_particle(self):
        # A particle between two walls 1% of its diameter apart, with a time step 20 times the contact
        # duration (explicitly allowed): the contact oscillator is unstable and the energy grows without
        # bound until it is no longer finite. The run must stop and say which particle.
        case = self.tmp / "blowup.yaml"
        case.write_text("""simulation:
  end_time: 1
  time_step: 1e-3
  allow_unsafe_time_step: true
  domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 5 mm]}
species:
  - {name: g, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2500}
particles:
  - {type: particle, species: g, radius: 0.5 mm, position: [2 mm, 2 mm, 0.5025 mm], velocity: [0, 0, -0.01]}
walls:
  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: g, point: [0, 0, 1.005 mm], normal: [0, 0, -1]}
""")
        run = dpmapp("run", case, "-o", self.tmp / "blow")
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        # Stopped by the overlap guard, the domain check (outside_domain: stop, the default) or the finite-state
        # check; each names particle 0.
        self.assertRegex(run.stderr, r"particle 0 (has a non-finite state|and walls\[\d+\] overlap by|left the domain)")

    def test_run_name_cannot_lead_out_of_the_working_folder(self):
        # Issue 10.7: `simulation.name: ../../escape` without -o made the run folder two levels up.
        work = self.tmp / "a" / "b"
        work.mkdir(parents=True)
        case = work / "escape.yaml"
        case.write_text(TINY.replace("TIME_STEP", "name: ../../escape"))
        run = dpmapp("run", case.name, cwd=work)
        self.assertEqual(run.returncode, 2, run.stdout + run.stderr)
        self.assertIn("escape.yaml:5:9: error: 'name' must be a plain name", run.stderr)
        self.assertEqual(sorted(p.relative_to(self.tmp).as_posix() for p in self.tmp.rglob("*")),
                         ["a", "a/b", "a/b/escape.yaml"], "nothing written anywhere")

    def test_max_memory_refuses_a_case_that_would_not_fit(self):
        # The resource guard: 1 particle budgets 1 KiB, so a 100-byte limit refuses it at its 'position' key.
        case = self.write_case()
        run = dpmapp("run", case, "-o", self.tmp / "never", "--max-memory", "100B")
        self.assertEqual(run.returncode, 2, run.stdout + run.stderr)
        self.assertIn("tiny.yaml:11:60: error: this insertion (one particle) would create 1 particle,", run.stderr)
        self.assertIn("more than the limit --max-memory 100 B", run.stderr)
        self.assertFalse((self.tmp / "never").exists())
        self.assertEqual(dpmapp("check", case, "--max-memory", "1MiB").returncode, 0)
        bad = dpmapp("check", case, "--max-memory", "plenty")
        self.assertEqual(bad.returncode, 64)
        self.assertIn("--max-memory 'plenty' is not a size", bad.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
