#!/usr/bin/env python3
"""Checkpoint and restart, end to end through the dpmapp executable.

The scene (tests/cli/cases/restart_mix.yaml) has friction and rolling springs, a periodic axis with gravity
along it, moving walls, insertion from two species during the run and an outflow box. Every check compares
the simulation state digest that `dpmapp inspect` prints (a hash of every byte of the saved state:
particles, contact history, walls, inserters, random stream, clock) with the uninterrupted run's, and the
output series with the uninterrupted run's.

Usage: test_restart.py <path to dpmapp> <source dir>   (with the project's .venv python: h5py)
"""
import json
import os
import pathlib
import random
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

DPMAPP = pathlib.Path(sys.argv[1]).resolve()
ROOT = pathlib.Path(sys.argv[2]).resolve()
CASE = ROOT / "tests" / "cli" / "cases" / "restart_mix.yaml"
END_STEP = 6000  # end_time 0.06 s / time_step 1e-5 s


def dpmapp(*args):
    return subprocess.run([str(DPMAPP), *map(str, args)], capture_output=True, text=True, timeout=300)


def checkpoints(folder):
    return sorted((folder / "checkpoints").glob("checkpoint_*.dpmckpt"))


def digest(checkpoint):
    r = dpmapp("inspect", checkpoint)
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    return info["step"], info["state_digest"]


def pvd_entries(pvd):
    return re.findall(r'<DataSet timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read_text())



def hdf5_contents(path):
    """Every attribute ("<object>@<name>") and dataset of an HDF5 file: values as bytes with dtype and shape
    (h5py: the test runs with the project's .venv python)."""
    import h5py
    import numpy as np

    def value(v):
        if isinstance(v, (str, bytes)):
            return v
        a = np.asarray(v)
        return (str(a.dtype), a.shape, a.tobytes())

    out = {}

    def visit(name, obj):
        for key, v in obj.attrs.items():
            out[f"/{name}@{key}".replace("//", "/")] = value(v)
        if isinstance(obj, h5py.Dataset):
            out[f"/{name}"] = value(obj[()])

    with h5py.File(path, "r") as f:
        visit("", f)
        f.visititems(visit)
    return out

class Restart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_restart_"))
        cls.straight = cls.tmp / "straight"
        r = dpmapp("run", CASE, "-o", cls.straight)
        assert r.returncode == 0, r.stdout + r.stderr
        cls.final = digest(checkpoints(cls.straight)[-1])
        assert cls.final[0] == END_STEP, cls.final

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def assertSameSeries(self, folder):
        """The restarted run's files list every snapshot once, in time order, as the straight run does."""
        for name in ("particles.pvd", "walls.pvd"):
            entries = pvd_entries(folder / name)
            times = [float(t) for t, _ in entries]
            self.assertEqual(times, sorted(times), name)
            self.assertEqual(len({f for _, f in entries}), len(entries), f"{name} lists a file twice")
            for _, f in entries:
                self.assertTrue((folder / f).is_file(), f)
            self.assertEqual(entries, pvd_entries(self.straight / name), name)
        for name in ("energy.csv", "energy_balance.csv"):
            self.assertEqual((folder / name).read_bytes(), (self.straight / name).read_bytes(), name)

    def test_half_then_restart_with_later_end_time_is_bit_identical(self):
        half_case = self.tmp / "half.yaml"
        half_case.write_text(CASE.read_text().replace("end_time: 0.06 s", "end_time: 0.03 s"))
        folder = self.tmp / "half"
        r = dpmapp("run", half_case, "-o", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        last = checkpoints(folder)[-1]
        self.assertEqual(digest(last)[0], END_STEP // 2)
        r = dpmapp("run", CASE, "--restart", last)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(digest(checkpoints(folder)[-1]), self.final)
        self.assertSameSeries(folder)
        summary = json.loads((folder / "summary.json").read_text())
        self.assertEqual([s["began"] for s in summary["segments"]], ["start", "restart"])
        self.assertEqual(summary["status"], "complete")

    def test_sigkill_at_a_random_step_then_resume_is_bit_identical(self):
        seed = int(os.environ.get("DPM_TEST_SEED", random.randrange(1 << 30)))
        rng = random.Random(seed)
        folder = self.tmp / "killed"
        proc = subprocess.Popen([str(DPMAPP), "run", CASE, "-o", folder], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        deadline = time.time() + 120
        while not checkpoints(folder) and proc.poll() is None and time.time() < deadline:
            time.sleep(0.002)
        time.sleep(rng.uniform(0, 0.15))  # the run takes about 2 s, its first checkpoint (step 1000) ~0.4 s
        # The test tests a kill only if the kill lands in the middle of the run: the process must still be
        # running when it is sent, be ended by it (-SIGKILL, not exit status 0), and have left its newest
        # checkpoint before the end step. (A run that ended first used to pass here without testing anything.)
        self.assertIsNone(proc.poll(), f"the run ended before the kill (seed {seed})")
        proc.send_signal(signal.SIGKILL)
        self.assertEqual(proc.wait(), -signal.SIGKILL, f"the run was not ended by the kill (seed {seed})")
        left = checkpoints(folder)
        self.assertTrue(left, f"no checkpoint before the kill (seed {seed})")
        killed_at = digest(left[-1])[0]
        self.assertLess(killed_at, END_STEP, f"the newest checkpoint is the end's: the kill came too late (seed {seed})")
        r = dpmapp("resume", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(digest(checkpoints(folder)[-1]), self.final,
                         f"resumed from step {killed_at} (seed {seed}, set DPM_TEST_SEED to repeat)")
        self.assertSameSeries(folder)
        # Nothing half-written under a real name, no temporary file left behind by the finished run.
        self.assertFalse([p for p in folder.rglob(".*tmp*")], "temporary files left")

    def test_sigterm_writes_a_checkpoint_and_stops(self):
        folder = self.tmp / "terminated"
        proc = subprocess.Popen([str(DPMAPP), "run", CASE, "-o", folder], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        while not (folder / "particles.pvd").exists() and proc.poll() is None:
            time.sleep(0.002)
        # The signal comes at the first snapshot (step 0) of a 2 s run: a run that ended first is a failure of
        # the test, reported as one (it used to be skipped, which hid it).
        self.assertIsNone(proc.poll(), "the run ended before the signal was sent")
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=120)
        self.assertEqual(proc.returncode, 128 + signal.SIGTERM, err)
        self.assertIn("dpmapp resume", err)
        step = digest(checkpoints(folder)[-1])[0]
        self.assertLess(step, END_STEP)
        summary = json.loads((folder / "summary.json").read_text())
        self.assertEqual(summary["status"], "interrupted")
        r = dpmapp("resume", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(digest(checkpoints(folder)[-1]), self.final)
        self.assertSameSeries(folder)

    def test_damaged_truncated_and_foreign_checkpoints_are_refused(self):
        source = checkpoints(self.straight)[-1]
        data = source.read_bytes()
        cases = {
            "damaged": data[:len(data) // 2] + bytes([data[len(data) // 2] ^ 0x01]) + data[len(data) // 2 + 1:],
            "truncated": data[: len(data) - 100],
            "not a dpmapp checkpoint": b"hello, I am not a checkpoint\n" * 10,
            "header is incomplete": data[:20],
        }
        for expected, content in cases.items():
            with self.subTest(expected):
                folder = self.tmp / ("bad_" + expected.replace(" ", "_"))
                (folder / "checkpoints").mkdir(parents=True)
                bad = folder / "checkpoints" / "checkpoint_000000001000.dpmckpt"
                bad.write_bytes(content)
                r = dpmapp("run", CASE, "--restart", bad)
                self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
                self.assertIn(expected, r.stderr)
                self.assertIn(str(bad), r.stderr)
                self.assertNotIn("Traceback", r.stderr)

    def test_resume_skips_a_damaged_newest_checkpoint(self):
        folder = self.tmp / "fallback"
        shutil.copytree(self.straight, folder)
        for f in checkpoints(folder)[-1:]:
            f.unlink()  # the run as it was one checkpoint before its end
        newest = checkpoints(folder)[-1]
        data = bytearray(newest.read_bytes())
        data[-10] ^= 0xFF
        newest.write_bytes(bytes(data))
        r = dpmapp("resume", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("warning: skipping", r.stderr)
        self.assertIn("damaged", r.stderr)
        self.assertEqual(digest(checkpoints(folder)[-1]), self.final)

    def test_an_unsafe_change_is_refused_with_the_key(self):
        changed = self.tmp / "changed.yaml"
        changed.write_text(CASE.read_text().replace("friction: 0.5", "friction: 0.6"))
        r = dpmapp("run", changed, "--restart", checkpoints(self.straight)[0])
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("contact_laws[0].tangential.friction", r.stderr)
        self.assertIn(f"{changed}:", r.stderr)  # file:line of the changed key

    def test_run_folder_holds_the_case_the_effective_case_and_a_summary(self):
        self.assertEqual((self.straight / "case.yaml").read_text(), CASE.read_text())
        r = dpmapp("check", self.straight / "run.yaml")
        self.assertEqual(r.returncode, 0, r.stderr)
        effective = (self.straight / "run.yaml").read_text()
        self.assertIn("max_attempts: 100", effective)  # a default the case leaves out
        self.assertIn("every_wall_seconds: 1800 s", effective)
        summary = json.loads((self.straight / "summary.json").read_text())
        self.assertEqual(summary["time"]["steps"], END_STEP)
        p = summary["particles"]
        self.assertEqual(p["now"], 120 + p["inserted_during_run"] - p["removed_during_run"])
        self.assertGreater(p["inserted_during_run"], 0)
        self.assertGreater(p["removed_during_run"], 0)
        e = summary["energy_J"]
        # Contacts only dissipate (or store a little): the balance's residual is positive and smaller than
        # everything that came in.
        self.assertGreater(e["dissipated_or_stored_in_contacts"], 0)
        self.assertLess(e["dissipated_or_stored_in_contacts"], e["at_start"] + e["brought_by_insertion"] + abs(e["periodic_wrapping"]))
        self.assertGreater(summary["cost"]["particle_steps_per_second"], 0)

    def test_an_existing_run_folder_is_not_overwritten(self):
        r = dpmapp("run", CASE, "-o", self.straight)
        self.assertEqual(r.returncode, 64)
        self.assertIn("dpmapp resume", r.stderr)


# The scene above with every kind of output, on schedules that --steps stops fall on or between.
ALL_OUTPUTS = """outputs:
  - {type: vtk, every_steps: 500, contacts: true}
  - {type: hdf5, every_steps: 250, contacts: true}
  - {type: energy_series, every_steps: 100}
  - {type: energy_balance, every_steps: 75}
  - {type: particle_trace, every_steps: 50, max_particles: 5}
"""

# What summary.json may differ in between a run that stopped and went on and one that never stopped: the
# cost of the run is measured (wall clock, and the memory of each process: peak resident memory and the
# executable's own before the case, and the most particles that process held). "segments" is the record of
# the stops themselves, checked apart. The particle-steps summed over the segments are not measured: equal.
SUMMARY_MEASURED = ("wall_seconds", "particle_steps_per_second", "peak_memory_bytes", "memory_before_case_bytes",
                    "run_memory_bytes_per_particle", "peak_particles_of_this_process")


def all_outputs_case(folder, end_time=None):
    text = CASE.read_text()
    start = text.index("outputs:")
    stop = text.index("checkpoint:")
    text = text[:start] + ALL_OUTPUTS + "\n" + text[stop:]
    if end_time:
        text = text.replace("end_time: 0.06 s", f"end_time: {end_time}")
    path = folder / ("all_outputs.yaml" if end_time is None else "all_outputs_short.yaml")
    path.write_text(text)
    return path


def checkpoint_sections(path):
    """The sections of a checkpoint file (docs/restart.md: a 32-byte header, then name/content strings)."""
    data = path.read_bytes()
    assert data[:8] == b"DPMCKPT\n", path
    sections, at = {}, 32
    def string():
        nonlocal at
        (n,) = struct.unpack_from("<Q", data, at)
        at += 8 + n
        return data[at - n:at]
    while at < len(data):
        name = string().decode()
        sections[name] = string()
    return sections


def segments_of(record):
    """The segments of a run record without their wall-clock seconds."""
    return [(s["began"], s["start_step"], s["end_step"], s["ended"]) for s in record["segments"]]


class StepsThenResume(unittest.TestCase):
    """`run --steps N` is a planned stop: `resume` then ends with a folder equal, file for file and byte for
    byte, to that of a run that never stopped; only measured costs and the record of the stops differ."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_steps_"))
        cls.case = all_outputs_case(cls.tmp)
        cls.straight = cls.tmp / "straight"
        r = dpmapp("run", cls.case, "-o", cls.straight)
        assert r.returncode == 0, r.stdout + r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def stop(self, folder, step, *command):
        r = dpmapp(*command, "--steps", step)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(digest(checkpoints(folder)[-1])[0], step)
        return r

    def assertSameFolder(self, folder, segments, started_with=None, restart_step=None):
        """`started_with`: the case the run started with, when a restart changed it. The folder then keeps it as
        case.yaml and the restart's case (the straight run's) as case_history/case_restart_<step>.yaml."""
        files = {p.relative_to(folder) for p in folder.rglob("*") if p.is_file()}
        expected = {p.relative_to(self.straight) for p in self.straight.rglob("*") if p.is_file()}
        if started_with is not None:
            history = pathlib.Path(f"case_history/case_restart_{restart_step:012d}.yaml")
            with self.subTest("the case history"):
                self.assertIn(history, files)
                self.assertEqual((folder / "case.yaml").read_bytes(), started_with.read_bytes())
                self.assertEqual((folder / history).read_bytes(), (self.straight / "case.yaml").read_bytes())
            files -= {history, pathlib.Path("case.yaml")}
            expected -= {pathlib.Path("case.yaml")}
        with self.subTest("the same files"):
            self.assertEqual(sorted(map(str, files - expected)), [], "files the straight run does not have")
            self.assertEqual(sorted(map(str, expected - files)), [], "files of the straight run missing")
        for name in sorted(files & expected):
            mine, theirs = folder / name, self.straight / name
            with self.subTest(str(name)):
                if name == pathlib.Path("summary.json"):
                    a, b = json.loads(mine.read_text()), json.loads(theirs.read_text())
                    self.assertEqual(segments_of(a), segments)
                    self.assertEqual(a["segments"][-1]["end_step"], b["segments"][-1]["end_step"])
                    for s in (a, b):
                        del s["segments"]
                        for key in SUMMARY_MEASURED:
                            del s["cost"][key]
                    self.assertEqual(a, b)
                elif name.parts[0] == "checkpoints":
                    a, b = checkpoint_sections(mine), checkpoint_sections(theirs)
                    self.assertEqual(a.keys(), b.keys())
                    for section in a:
                        if section != "run":  # the run record: the segments, with wall-clock seconds
                            self.assertEqual(a[section], b[section], f"section {section}")
                    record = json.loads(a["run"][8:])  # the section holds one string: its length, then JSON
                    steps = [(s["start_step"], s["end_step"]) for s in record["segments"]]
                    self.assertEqual(steps[0][0], 0)
                    self.assertEqual(steps[-1][1], json.loads(b["run"][8:])["segments"][-1]["end_step"])
                    for k in range(1, len(steps)):
                        self.assertEqual(steps[k][0], steps[k - 1][1], "segments are contiguous")
                elif name.suffix == ".h5" and started_with is not None:
                    # The HDF5 file records the case the run started with (/case), as the folder's case.yaml
                    # does: that differs from the straight run's, everything else is the same.
                    a, b = hdf5_contents(mine), hdf5_contents(theirs)
                    self.assertEqual(a.pop("/case@text"), started_with.read_text())
                    self.assertEqual(b.pop("/case@text"), (self.straight / "case.yaml").read_text())
                    for c in (a, b):
                        for key in ("/case@path", "/case@effective"):
                            c.pop(key)
                    self.assertIn("/snapshots/000001/position", a)
                    self.assertEqual(a, b)
                else:
                    self.assertTrue(mine.read_bytes() == theirs.read_bytes(), f"{name} differs")

    def test_straight_runs_are_byte_identical(self):
        # The premise of the comparisons below: nothing but the measured costs depends on when a run ran.
        time.sleep(1.1)  # a timestamp in seconds would differ
        again = self.tmp / "again"
        r = dpmapp("run", self.case, "-o", again)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameFolder(again, [("start", 0, END_STEP, "end")])

    def test_a_steps_stop_says_so_and_writes_no_final_snapshot(self):
        folder = self.tmp / "stopped"
        r = self.stop(folder, 2230, "run", self.case, "-o", folder)
        self.assertIn("stopped at step 2230", r.stdout)
        self.assertIn("before end_time", r.stdout)
        self.assertIn(f"dpmapp resume {folder}", r.stdout)
        summary = json.loads((folder / "summary.json").read_text())
        self.assertEqual(summary["status"], "stopped")
        self.assertEqual(summary["segments"][-1]["ended"], "steps")
        self.assertEqual(summary["time"]["steps"], 2230)
        self.assertEqual((folder / "energy.csv").read_text().splitlines()[-1].split(",")[0], "2200")
        self.assertEqual(pvd_entries(folder / "particles.pvd")[-1][1], "particles_000004.vtu")
        r = self.stop(folder, 3000, "resume", folder)
        self.assertIn("stopped at step 3000", r.stdout)
        self.assertEqual(json.loads((folder / "summary.json").read_text())["status"], "stopped")

    def test_steps_then_resume_equals_the_straight_run(self):
        folder = self.tmp / "one_stop"
        step = 2230  # between the snapshots and rows of every output, and between checkpoints
        self.stop(folder, step, "run", self.case, "-o", folder)
        self.assertEqual(dpmapp("resume", folder).returncode, 0)
        self.assertSameFolder(folder, [("start", 0, step, "steps"), ("restart", step, END_STEP, "end")])

    def test_two_steps_segments_then_resume_equal_the_straight_run(self):
        folder = self.tmp / "two_stops"
        # The first stop falls on a snapshot of every output and on a checkpoint, the second on none.
        self.stop(folder, 2000, "run", self.case, "-o", folder)
        self.stop(folder, 3370, "resume", folder)
        self.assertEqual(dpmapp("resume", folder).returncode, 0)
        self.assertSameFolder(folder, [("start", 0, 2000, "steps"), ("restart", 2000, 3370, "steps"),
                                       ("restart", 3370, END_STEP, "end")])

    def test_restart_with_steps_then_resume_equals_the_straight_run(self):
        folder = self.tmp / "restarted"
        short = all_outputs_case(self.tmp, "0.03 s")
        r = dpmapp("run", short, "-o", folder)
        self.assertEqual(r.returncode, 0, r.stderr)
        # The stop's checkpoint is among the newest `keep` at the end, unless the resumed run drops it.
        self.stop(folder, 4410, "run", self.case, "--restart", checkpoints(folder)[-1])
        self.assertEqual(dpmapp("resume", folder).returncode, 0)
        self.assertSameFolder(folder, [("start", 0, END_STEP // 2, "end"), ("restart", END_STEP // 2, 4410, "steps"),
                                       ("restart", 4410, END_STEP, "end")], started_with=short,
                              restart_step=END_STEP // 2)

    def test_sigterm_then_resume_equals_the_straight_run(self):
        folder = self.tmp / "signalled"
        proc = subprocess.Popen([str(DPMAPP), "run", self.case, "-o", folder], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        while not (folder / "particles.pvd").exists() and proc.poll() is None:
            time.sleep(0.002)
        self.assertIsNone(proc.poll(), "the run ended before the signal was sent")  # a failure, never a skip
        proc.send_signal(signal.SIGTERM)
        self.assertEqual(proc.wait(timeout=120), 128 + signal.SIGTERM, "the signal must stop the run")
        step = digest(checkpoints(folder)[-1])[0]
        self.assertLess(step, END_STEP)
        self.assertEqual(dpmapp("resume", folder).returncode, 0)
        self.assertSameFolder(folder, [("start", 0, step, "signal"), ("restart", step, END_STEP, "end")])

    def test_steps_checkpoints_even_without_at_end_and_says_when_it_cannot(self):
        for setting, resumable in (("at_end: false", True), ("enabled: false", False)):
            with self.subTest(setting):
                case = self.tmp / (setting.split(":")[0] + ".yaml")
                case.write_text(self.case.read_text().replace("keep: 3", f"keep: 3\n  {setting}"))
                folder = self.tmp / ("stop_" + setting.split(":")[0])
                r = dpmapp("run", case, "-o", folder, "--steps", 300)
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                self.assertIn("stopped at step 300", r.stdout)
                self.assertEqual(json.loads((folder / "summary.json").read_text())["status"], "stopped")
                if resumable:
                    self.assertEqual(digest(checkpoints(folder)[-1])[0], 300)
                    self.assertIn(f"dpmapp resume {folder}", r.stdout)
                else:
                    self.assertEqual(checkpoints(folder), [])
                    self.assertIn("cannot be resumed", r.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
