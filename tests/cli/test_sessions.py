#!/usr/bin/env python3
"""One run per folder, and what a run reports while and after it runs (issue 12, items 3-5).

- the run folder is locked: a second resume of a running folder is refused, exit 64, and writes nothing; a
  lock left by a killed run does not block a later resume;
- the cost counts the particles of every step: a run whose particles all leave (free fall into a delete box)
  reports the particle-steps they lived, computed here from free fall (Verlet integrates constant gravity
  exactly: z_k = z0 - g (k dt)^2 / 2);
- progress after a restart is of the restarted segment, not of every step since step 0;
- a batch log (stdout not a terminal) has the build summary before the first step and progress lines;
- resuming a complete run says so in one line and changes nothing.
Usage: test_sessions.py <path to dpmapp> <source dir>
"""
import json
import math
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
# cases/settling.yaml made small enough for the sanitizer build: 200 particles for 0.05 s (about 15,000 steps;
# the number, END_STEP, is taken from a complete run in setUpModule).
SMALL_SETTLING = (ROOT / "cases/settling.yaml").read_text().replace("count: 1000", "count: 200").replace(
    "end_time: 0.15 s", "end_time: 0.05 s")
END_STEP = None


def setUpModule():
    global END_STEP
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_sessions_steps_"))
    try:
        case = tmp / "settling.yaml"
        case.write_text(SMALL_SETTLING)
        r = dpmapp("run", case, "-o", tmp / "run")
        assert r.returncode == 0, r.stderr
        END_STEP = json.loads((tmp / "run/summary.json").read_text())["time"]["steps"]
        assert END_STEP > 2000, END_STEP  # the tests below stop at 1,000
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def dpmapp(*args, timeout=300):
    return subprocess.run([str(DPMAPP), *map(str, args)], capture_output=True, text=True, timeout=timeout)


def start(*args, log):
    return subprocess.Popen([str(DPMAPP), *map(str, args)], stdout=log, stderr=subprocess.STDOUT, text=True)


def wait_for(predicate, seconds=60):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def settling(folder, energy=False):
    text = SMALL_SETTLING
    if energy:
        text = text.replace("stages:", "  - {type: energy_series, every_steps: 100}\n\nstages:")
    path = folder / ("settling_energy.yaml" if energy else "settling.yaml")
    path.write_text(text)
    return path


# Free fall without contacts: particle i starts at rest at height H_i and is removed when its centre enters
# the delete box below z = 0. The contact law is soft (t_c = 7 ms) so that the step may be 0.1 ms: they never touch.
G, DT = 9.81, 1e-4
HEIGHTS = [0.01, 0.02, 0.035, 0.05, 0.08]
FALL = f"""simulation:
  end_time: 0.2 s
  time_step: {DT} s
  domain: {{min: [-1, -1, -1], max: [1, 1, 1]}}
  gravity: [0, 0, -{G}]
species:
  - {{name: g, density: 2500}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, stiffness: 1, damping: 0}}
particles:
PARTICLES
boundaries:
  - {{type: delete_box, region: {{min: [-1, -1, -1], max: [1, 1, 0]}}}}
"""


def removal_step(height):
    """The first step k with z_k = H - g (k dt)^2 / 2 inside the delete box (z < 0)."""
    k = math.floor(math.sqrt(2 * height / G) / DT)
    while height - 0.5 * G * (k * DT) ** 2 >= 0:
        k += 1
    return k


class Sessions(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_sessions_"))
        self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def test_second_resume_of_a_running_folder_is_refused(self):
        case = settling(self.tmp, energy=True)
        folder = self.tmp / "run"
        self.assertEqual(dpmapp("run", case, "-o", folder, "--steps", 1000).returncode, 0)
        with open(self.tmp / "first.log", "w") as log:
            first = start("resume", folder, log=log)
            try:
                self.assertTrue(wait_for(lambda: "particles," in (self.tmp / "first.log").read_text()))
                second = dpmapp("resume", folder, timeout=60)
                self.assertEqual(second.returncode, 64, second.stdout + second.stderr)
                self.assertIn("is in use by dpmapp pid", second.stderr)
                self.assertIn(str(first.pid), second.stderr)
                overwrite = dpmapp("run", case, "-o", folder, "--overwrite", timeout=60)
                self.assertEqual(overwrite.returncode, 64, overwrite.stderr)
                self.assertEqual(first.wait(timeout=300), 0)
            finally:
                first.kill()
        # One run wrote the series: each row once, in order: steps 0, 100, ... and the last.
        self.assertEqual(json.loads((folder / "summary.json").read_text())["time"]["steps"], END_STEP)
        rows = (folder / "energy.csv").read_text().splitlines()[1:]
        steps = [int(r.split(",")[0]) for r in rows]
        self.assertEqual(steps, list(range(0, END_STEP, 100)) + [END_STEP])

    def test_lock_of_a_killed_run_does_not_block_a_resume(self):
        folder = self.tmp / "run"
        self.assertEqual(dpmapp("run", settling(self.tmp), "-o", folder, "--steps", 500).returncode, 0)
        with open(self.tmp / "killed.log", "w") as log:
            killed = start("resume", folder, log=log)
            self.assertTrue(wait_for(lambda: "particles," in (self.tmp / "killed.log").read_text()))
            killed.send_signal(signal.SIGKILL)
            killed.wait(timeout=60)
        self.assertTrue((folder / ".dpmapp.lock").exists())  # left behind, as a kill leaves it
        r = dpmapp("resume", folder, "--steps", 1000)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("stopped at step 1000", r.stdout)

    def test_cost_counts_the_particles_of_each_step(self):
        particles = "\n".join(f"  - {{type: particle, species: g, radius: 1 mm, position: [{0.01 * i}, 0, {h}]}}"
                              for i, h in enumerate(HEIGHTS))
        case = self.tmp / "fall.yaml"
        case.write_text(FALL.replace("PARTICLES", particles))
        r = dpmapp("run", case, "-o", self.tmp / "fall")
        self.assertEqual(r.returncode, 0, r.stderr)
        summary = json.loads((self.tmp / "fall/summary.json").read_text())
        self.assertEqual(summary["particles"]["now"], 0)
        # After each step the particles still present are counted: particle i for steps 1 .. K_i - 1.
        expected = sum(removal_step(h) - 1 for h in HEIGHTS)
        cost = summary["cost"]
        self.assertLessEqual(abs(cost["particle_steps"] - expected), len(HEIGHTS), (cost, expected))
        self.assertGreater(cost["particle_steps_per_second"], 0)
        self.assertEqual(cost["peak_particles_of_this_process"], len(HEIGHTS))
        self.assertGreater(cost["run_memory_bytes_per_particle"], 0)
        rate = re.search(r"\(([0-9.e+]+) particle-steps/s\)", r.stdout)
        self.assertIsNotNone(rate, r.stdout)
        self.assertGreater(float(rate.group(1)), 0)

    def test_batch_log_has_the_summary_first_and_progress_after_a_restart(self):
        folder = self.tmp / "run"
        stop = END_STEP // 2  # half the steps done before the restart
        r = dpmapp("run", settling(self.tmp), "-o", folder, "--steps", stop)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads((folder / "summary.json").read_text())["status"], "stopped")
        log_path = self.tmp / "resume.log"
        with open(log_path, "w") as log:
            resumed = start("resume", folder, "--progress-every", "0.1", log=log)
            try:
                # Written while the run steps, not at exit (stdout into a file is line-buffered).
                self.assertTrue(wait_for(lambda: "200 particles, 5 walls" in log_path.read_text()))
                self.assertIsNone(resumed.poll(), "the summary must appear while the run is still going")
                self.assertEqual(resumed.wait(timeout=300), 0)
            finally:
                resumed.kill()
        text = log_path.read_text()
        lines = re.findall(r"progress: ([0-9.]+)%  t = \S+ s  step (\d+)  wall ([0-9.]+) s  ETA \d+ s  ([0-9.e+]+) "
                           r"particle-steps/s", text)
        self.assertTrue(lines, text)
        for percent, step, wall, rate in lines:
            # The rate is of this segment's steps: 200 particles times (step - stop) in `wall` seconds.
            # (Counted from step 0, as before, it would be 2 to 20 times larger here: more than the bound.)
            done = 200 * (int(step) - stop)
            self.assertLessEqual(float(rate) * float(wall), 1.5 * done + 200 * 500, (step, wall, rate))
            self.assertGreater(float(percent), 100 * stop / END_STEP - 1)
        self.assertEqual(json.loads((folder / "summary.json").read_text())["status"], "complete")

    def test_resuming_a_complete_run_changes_nothing(self):
        folder = self.tmp / "run"
        self.assertEqual(dpmapp("run", settling(self.tmp), "-o", folder, "--steps", END_STEP).returncode, 0)
        summary = (folder / "summary.json").read_bytes()
        self.assertEqual(json.loads(summary)["status"], "complete")
        before = sorted(p.name for p in folder.rglob("*"))
        r = dpmapp("resume", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(r.stdout.strip().splitlines()), 1, r.stdout)
        self.assertIn("is complete", r.stdout)
        self.assertEqual((folder / "summary.json").read_bytes(), summary)
        self.assertEqual(sorted(p.name for p in folder.rglob("*")), before)

    def test_the_log_and_the_summary_name_the_events_that_fired(self):
        """An event at t = 0.01 s (step 100 of the free fall below: dt = 1e-4 s) is logged once with its time and
        step, and summary.json counts it; one that never comes (t = 1 s) is counted as fired 0 times."""
        case = self.tmp / "fall.yaml"
        case.write_text(FALL.replace("PARTICLES", "  - {type: particle, species: g, position: [0, 0, 0.5], radius: 1 mm}")
                        + "events:\n  - {name: tilt, at: 0.01 s, actions: [{type: set_gravity, gravity: [1, 0, -9.81]}]}\n"
                        + "  - {name: never, at: 1 s, actions: [{type: set_gravity, gravity: [0, 0, 0]}]}\n")
        r = dpmapp("run", case, "-o", self.tmp / "run")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(r.stdout.count("event 'tilt' at t = 0.01 s (step 100): gravity (1, 0, -9.81) m/s^2"), 1, r.stdout)
        self.assertNotIn("event 'never'", r.stdout)
        summary = json.loads((self.tmp / "run/summary.json").read_text())
        self.assertEqual(summary["events"], [{"name": "tilt", "fired": 1}, {"name": "never", "fired": 0}])

    def test_file_lists_agree_after_run_and_resume(self):
        """The 'outputs in' list and summary.json's files: the same after one run and after a stop and resume
        (relative to the run folder, however it was named), and every file listed exists."""
        case = settling(self.tmp, energy=True)
        straight = dpmapp("run", case, "-o", self.tmp / "straight")
        self.assertEqual(straight.returncode, 0, straight.stderr)
        self.assertEqual(dpmapp("run", case, "-o", self.tmp / "stopped", "--steps", 1000).returncode, 0)
        resumed = dpmapp("resume", (self.tmp / "stopped").resolve())  # an absolute name, unlike the run's

        def listed(output):
            return output.split("outputs in ", 1)[1].splitlines()[1:]

        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(listed(straight.stdout), listed(resumed.stdout))
        files = json.loads((self.tmp / "straight/summary.json").read_text())["files"]
        self.assertEqual(files, json.loads((self.tmp / "stopped/summary.json").read_text())["files"])
        self.assertEqual([f"  {f}" for f in files], listed(straight.stdout))
        self.assertIn("energy.csv", files)
        self.assertIn("summary.json", files)
        for f in files:
            self.assertTrue((self.tmp / "stopped" / f).is_file(), f)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
