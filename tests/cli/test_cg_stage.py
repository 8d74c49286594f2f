#!/usr/bin/env python3
"""The coarse-graining stage end to end (issue 14; docs/coarse-graining.md), read back with h5py.

A layer of beads settles on a floor in a box periodic in x and y; the case has an hdf5 output and three cg stages
sampled on the same schedule. Checked against values computed here from particles.h5 (never against another
dpmapp field): the depth profile's density integrates to the total mass; averaged over the whole box the density is
M/V and the contact stress is the virial sum l f / V of the snapshot's contacts; `dpmapp cg --from` on the run's
snapshots gives the same files as the in-line stages, byte for byte; a run stopped and resumed gives the same
files as one that ran through (the PNG plots too); a field that needs contacts on snapshots without them is a
clear error.
Usage: test_cg_stage.py <path to dpmapp>
"""
import pathlib
import subprocess
import sys
import tempfile
import unittest
import zlib

import h5py
import numpy as np

DPMAPP = pathlib.Path(sys.argv[1]).resolve()

CASE = """simulation:
  name: layer
  end_time: 0.04 s
  domain: {{min: [0, 0, -0.004], max: [0.012, 0.012, 0.02]}}
  gravity: [0, 0, -9.81]
  seed: 3
species:
  - {{name: glass, density: 2500}}
contact_laws:
  - normal: {{type: linear_spring_dashpot, restitution: 0.5, contact_duration: 2e-4 s}}
walls:
  - {{type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}}
boundaries:
  - {{type: periodic, axis: x}}
  - {{type: periodic, axis: y}}
particles:
  - {{type: lattice, species: glass, radius: {{type: uniform, min: 0.45 mm, max: 0.55 mm}}, spacing: 1.2 mm,
     region: {{min: [0, 0, 0.0006], max: [0.012, 0.012, 0.006]}}, random_velocity: 0.05 m/s}}
outputs:
  - {{type: hdf5, interval: 0.005 s, contacts: {contacts}}}
checkpoint: {{every_steps: 150}}
stages:
  - {{type: cg, file: profile, average: xy, points: [768], kernel: lucy, width: 1 mm, mode: instantaneous,
     interval: 0.005 s, fields: [density, velocity, stress, interaction_force]}}
  - {{type: cg, file: box, average: xyz, mode: instantaneous, interval: 0.005 s, fields: [density, contact_stress]}}
  - {{type: cg, file: mean, average: xy, points: [24], width_in_diameters: 1, start: 0.02 s, interval: 0.005 s,
     fields: [volume_fraction, stress, shear_rate], formats: [hdf5, csv, png]}}
"""

BOX_VOLUME = 0.012 * 0.012 * 0.024


def run(args, cwd, expect=0):
    p = subprocess.run([str(DPMAPP), *args], cwd=cwd, capture_output=True, text=True)
    if p.returncode != expect:
        raise AssertionError(f"dpmapp {' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stdout}\n{p.stderr}")
    return p


def frames(path):
    with h5py.File(path, "r") as f:
        return {name: {k: g[k][()] for k in g} for name, g in f["frames"].items()}


PLOTS = ("mean_volume_fraction.png", "mean_stress.png", "mean_shear_rate.png")


def read_png(path):
    """(width, height, rows of RGB bytes) of an 8-bit RGB PNG without filters, as the plots are written."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    at, idat, size = 8, b"", None
    while at < len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        assert zlib.crc32(kind + body) == int.from_bytes(data[at + 8 + length:at + 12 + length], "big"), kind
        if kind == b"IHDR":
            size = (int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big"))
            assert body[8:10] == b"\x08\x02", "8-bit RGB"
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    width, height = size
    stride = 3 * width + 1
    assert len(raw) == stride * height
    return width, height, [raw[r * stride + 1:(r + 1) * stride] for r in range(height)]


class CgStage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name)
        (cls.dir / "layer.yaml").write_text(CASE.format(contacts="true"))
        run(["run", "layer.yaml", "-o", "whole"], cls.dir)
        cls.whole = cls.dir / "whole"

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def snapshots(self):
        with h5py.File(self.whole / "particles.h5", "r") as f:
            out = []
            for k in range(len(f["time"])):
                s = f["snapshots"][f"{k:06d}"]
                out.append({n: s[n][()] for n in ("id", "mass", "radius", "position")} |
                           {"c_" + n: s["contacts"][n][()] for n in s["contacts"]})
            return out

    def test_depth_profile_integrates_to_the_mass(self):
        # The grid covers the whole height and the kernel reaches no face (the floor at z = 0 is 4 mm above the
        # grid's bottom), so the integral is exactly M but for the midpoint rule on the grid: Lucy's kernel is C2 at
        # its cut-off (its third derivative jumps), which leaves an O(h^4) quadrature error that depends on where
        # each particle sits between points (measured 1.4e-5, 7.9e-7, 5.4e-8 at h = c/8, c/16, c/32). With h = c/32
        # (768 points): tolerance 2e-7. A kernel normalised in the wrong dimension or a lost particle is far off.
        with h5py.File(self.whole / "profile.h5", "r") as f:
            z = f["grid"]["z"][()]
            dz = z[1] - z[0]
            for k, snap in enumerate(self.snapshots()):
                rho = f["frames"][f"{k:06d}"]["density"][()]
                total = rho.sum() * dz * 0.012 * 0.012
                self.assertAlmostEqual(total / snap["mass"].sum(), 1.0, delta=2e-7)

    def test_whole_box_density_and_virial(self):
        # Averaged over the box the kernel is 1/V: density M/V and contact stress sum l f / V exactly (round-off).
        with h5py.File(self.whole / "box.h5", "r") as f:
            for k, snap in enumerate(self.snapshots()):
                g = f["frames"][f"{k:06d}"]
                self.assertAlmostEqual(g["density"][()][0] / (snap["mass"].sum() / BOX_VOLUME), 1.0, delta=1e-12)
                index = {i: n for n, i in enumerate(snap["id"])}
                virial = np.zeros((3, 3))
                for j in range(len(snap["c_first"])):
                    a = index[snap["c_first"][j]]
                    force = snap["c_normal_force"][j] + snap["c_tangential_force"][j]
                    if snap["c_wall"][j] >= 0:
                        branch = snap["position"][a] - snap["c_point"][j]
                    else:
                        b = index[snap["c_second"][j]]
                        distance = snap["radius"][a] + snap["radius"][b] - snap["c_overlap"][j]
                        branch = -distance * snap["c_normal"][j]
                    virial += np.outer(branch, force)
                virial /= BOX_VOLUME
                stress = g["contact_stress"][()].reshape(3, 3)
                scale = max(np.abs(virial).max(), 1e-30)
                self.assertLess(np.abs(stress - virial).max() / scale, 1e-10, f"snapshot {k}")
                if k == len(self.snapshots()) - 1:  # settled: the floor carries the weight (positive pressure)
                    self.assertGreater(stress[2, 2], 0)

    def test_profile_plots_are_pngs_with_lines(self):
        # Each field of the png stage is a valid 800 x 500 PNG; the stress plot draws six components, each in its
        # own colour: at least six distinct colours that are neither grey (axes, grid, text) nor white.
        for name in PLOTS:
            width, height, rows = read_png(self.whole / name)
            self.assertEqual((width, height), (800, 500), name)
        _, _, rows = read_png(self.whole / "mean_stress.png")
        colours = {bytes(row[k:k + 3]) for row in rows for k in range(0, len(row), 3)}
        coloured = {c for c in colours if max(c) - min(c) > 60}
        self.assertGreaterEqual(len(coloured), 6)

    def test_from_snapshots_equals_in_line(self):
        run(["cg", "layer.yaml", "--from", "whole"], self.dir)
        post = self.whole / "cg_from_snapshots"
        for name in ("profile.csv", "box.csv", "mean.csv") + PLOTS:
            self.assertEqual((self.whole / name).read_bytes(), (post / name).read_bytes(), name)
        for name in ("profile.h5", "box.h5", "mean.h5"):
            a, b = frames(self.whole / name), frames(post / name)
            self.assertEqual(a.keys(), b.keys())
            for frame in a:
                for field in a[frame]:
                    np.testing.assert_array_equal(a[frame][field], b[frame][field])
        # A second time without --overwrite: refused, nothing replaced.
        p = run(["cg", "layer.yaml", "--from", "whole"], self.dir, expect=64)
        self.assertIn("--overwrite", p.stderr)

    def test_stopped_and_resumed_run_gives_the_same_fields(self):
        run(["run", "layer.yaml", "-o", "stopped", "--steps", "300"], self.dir)
        run(["resume", "stopped"], self.dir)
        for name in ("profile.csv", "box.csv", "mean.csv") + PLOTS:
            self.assertEqual((self.whole / name).read_bytes(), (self.dir / "stopped" / name).read_bytes(), name)
        a, b = frames(self.whole / "mean.h5"), frames(self.dir / "stopped" / "mean.h5")
        self.assertEqual(len(a), 1)
        for field in a["000000"]:
            np.testing.assert_array_equal(a["000000"][field], b["000000"][field])

    def test_snapshots_of_another_case_and_a_folder_holding_the_run_are_refused(self):
        (self.dir / "other.yaml").write_text(CASE.format(contacts="true").replace("glass", "sand"))
        p = run(["cg", "other.yaml", "--from", "whole", "--snapshots", "whole/particles.h5", "-o", "elsewhere"],
                self.dir, expect=1)
        self.assertIn("coarse-grain them with the case of their run", p.stderr)
        p = run(["cg", "layer.yaml", "--from", "whole", "-o", ".", "--overwrite"], self.dir, expect=64)
        self.assertIn("would hold the run folder", p.stderr)
        self.assertTrue((self.whole / "particles.h5").exists())

    def test_contact_fields_need_contacts_in_the_snapshots(self):
        (self.dir / "bare.yaml").write_text(CASE.format(contacts="false"))
        run(["run", "bare.yaml", "-o", "bare", "--set", "simulation.end_time=0.025s"], self.dir)
        p = run(["cg", "bare.yaml", "--from", "bare"], self.dir, expect=1)
        self.assertRegex(p.stderr, r"bare\.yaml:\d+:\d+: these fields need the contacts, and snapshot 0 of")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
