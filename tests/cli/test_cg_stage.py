#!/usr/bin/env python3
"""The coarse-graining stage end to end (issue 14; docs/coarse-graining.md), read back with h5py.

A layer of beads settles on a floor in a box periodic in x and y; the case has an hdf5 output and three cg stages
sampled on the same schedule. Checked against values computed here from particles.h5 (never against another
dpmapp field): the depth profile's density integrates to the total mass; averaged over the whole box the density is
M/V and the contact stress is the virial sum l f / V of the snapshot's contacts; `dpmapp cg --from` on the run's
snapshots gives the same files as the in-line stages, byte for byte; a run stopped and resumed gives the same
files as one that ran through (the PNG plots too); a field that needs contacts on snapshots without them is a
clear error.
A short rotating drum (periodic along its axis) with cylindrical stages: r-z, r-theta-z (a VTK structured grid), the
whole annulus and an r profile. The r-z density integrates to the mass of particles.h5 (the midpoint rule's axis
term taken out), the annulus' is M/V, the structured grid's points and Cartesian components follow from the
cylinder, and `dpmapp cg --from` and a stopped and resumed run give the same files.
Usage: test_cg_stage.py <path to dpmapp>
"""
import base64
import pathlib
import subprocess
import sys
import tempfile
import unittest
import zlib

import h5py
import numpy as np
import re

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


DRUM = """simulation:
  name: drum
  end_time: 0.06 s
  domain: {min: [-0.0125, 0, -0.0125], max: [0.0125, 0.006, 0.0125]}
  gravity: [0, 0, -9.81]
  seed: 5
species:
  - {name: glass, density: 2500}
  - {name: steel, density: 7800}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 2e-4 s}
    tangential: {type: linear_coulomb, stiffness: 1000 N/m, friction: 0.5}
walls:
  - {type: cylinder, species: steel, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.01, particles: inside,
     angular_velocity: [0, 10, 0]}
boundaries:
  - {type: periodic, axis: y}
particles:
  - {type: lattice, species: glass, radius: {type: uniform, min: 0.45 mm, max: 0.55 mm}, spacing: 1.2 mm,
     region: {min: [-0.0062, 0, -0.0076], max: [0.0062, 0.006, 0.0015]}, random_velocity: 0.05 m/s}
outputs:
  - {type: hdf5, interval: 0.01 s, contacts: true}
checkpoint: {every_steps: 150}
stages:
  - {type: cg, file: rz, coordinates: cylindrical, axis: {point: [0, 0, 0], direction: [0, 1, 0]}, average: theta,
     r_range: [0, 0.0125], points: [50, 24], kernel: lucy, width: 2 mm, mode: instantaneous, interval: 0.01 s,
     fields: [density, velocity, stress, shear_rate]}
  - {type: cg, file: slices, coordinates: cylindrical, axis: {point: [0, 0, 0], direction: [0, 1, 0]}, average: none,
     r_range: [0, 0.0125], points: [25, 48, 12], kernel: lucy, width: 2 mm, mode: instantaneous, interval: 0.01 s,
     fields: [density, velocity, contact_stress]}
  - {type: cg, file: annulus, coordinates: cylindrical, axis: {point: [0, 0, 0], direction: [0, 1, 0]},
     average: r_theta_z, r_range: [0, 0.01], mode: instantaneous, interval: 0.01 s, fields: [density, velocity]}
  - {type: cg, file: profile, coordinates: cylindrical, axis: {point: [0, 0, 0], direction: [0, 1, 0]},
     average: theta_z, r_range: [0, 0.0125], points: [50], kernel: lucy, width_in_diameters: 2, start: 0.03 s,
     interval: 0.01 s, fields: [volume_fraction, velocity, shear_rate], formats: [hdf5, csv, png]}
"""

DRUM_FILES = ("profile.csv", "annulus.csv", "profile_volume_fraction.png", "profile_velocity.png",
              "profile_shear_rate.png", "rz.pvd", "slices.pvd") + tuple(
    f"{name}_{k:06d}.vts" for name in ("rz", "slices") for k in range(7))


def read_vts(path):
    """Points and point-data arrays of a VTK XML structured grid, appended base64 with zlib blocks (as VTK writes
    them): {name: array (points x components)}, points (points x 3)."""
    text = path.read_text()
    data = text[text.index("<AppendedData"):]
    data = data[data.index("_") + 1:]
    def array(offset, components):
        head = base64.b64decode(data[offset:offset + 16])  # UInt32: blocks, block size, last block size, ...
        blocks = int.from_bytes(head[0:4], "little")
        header_chars = 4 * -(-4 * (3 + blocks) // 3)
        header = base64.b64decode(data[offset:offset + header_chars])
        sizes = [int.from_bytes(header[4 * (3 + b):4 * (4 + b)], "little") for b in range(blocks)]
        raw = base64.b64decode(data[offset + header_chars:offset + header_chars + 4 * -(-sum(sizes) // 3)])
        out, at = b"", 0
        for size in sizes:
            out += zlib.decompress(raw[at:at + size])
            at += size
        return np.frombuffer(out, dtype="<f8").reshape(-1, components)
    arrays = {}
    for m in re.finditer(r'<DataArray type="Float64" Name="([^"]+)"(?: NumberOfComponents="(\d+)")? '
                         r'format="appended"[^>]*offset="(\d+)"', text):
        arrays[m.group(1)] = array(int(m.group(3)), int(m.group(2) or 1))
    return arrays


class CgCylindricalStage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name)
        (cls.dir / "drum.yaml").write_text(DRUM)
        run(["run", "drum.yaml", "-o", "whole"], cls.dir)
        cls.whole = cls.dir / "whole"
        with h5py.File(cls.whole / "particles.h5", "r") as f:
            cls.masses = [f["snapshots"][k]["mass"][()].sum() for k in sorted(f["snapshots"])]
        assert len(cls.masses) == 7

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rz_density_integrates_to_the_mass(self):
        # sum rho 2 pi r dr dz over r from 0 beyond the kernel's reach and z over the period (the kernel wraps):
        # the midpoint rule from the axis is O(h^2) off by (h^2 / 24) 2 pi sum_z rho(r_0) dz while particles are
        # within reach of the axis (the lattice's top at t = 0, the falling bed later); with that taken out, Lucy's
        # O(h^4) at h = c/8 (measured <= 9e-7 here; the unit test's 6e-7 at c/16 is its axis term's remainder):
        # tolerance 5e-6. The axis term itself is up to 1.7e-4 of M in the first frames.
        with h5py.File(self.whole / "rz.h5", "r") as f:
            self.assertEqual(f.attrs["coordinates"], "cylindrical")
            self.assertEqual((f.attrs["resolved"], f.attrs["averaged"]), ("r,z", "theta"))
            np.testing.assert_array_equal(f["grid"]["axis_direction"][()], [0, 1, 0])
            np.testing.assert_array_equal(f["grid"]["theta_zero"][()], [1, 0, 0])  # the default for an axis along y
            r, z = f["grid"]["r"][()], f["grid"]["z"][()]
            dr, dz = r[1] - r[0], z[1] - z[0]
            for k, mass in enumerate(self.masses):
                rho = f["frames"][f"{k:06d}"]["density"][()]
                self.assertEqual(rho.shape, (24, 50))
                raw = (rho * 2 * np.pi * r).sum() * dr * dz
                axis = dr * dr / 24 * 2 * np.pi * rho[:, 0].sum() * dz
                self.assertLess(abs((raw - axis) / mass - 1), 5e-6, f"frame {k}")

    def test_annulus_density_is_mass_over_volume(self):
        # r_theta_z over r < 10 mm (the drum: every centre is inside), the period 6 mm: rho = M / (pi R^2 L), exact.
        with h5py.File(self.whole / "annulus.h5", "r") as f:
            for k, mass in enumerate(self.masses):
                rho = f["frames"][f"{k:06d}"]["density"][()]
                self.assertAlmostEqual(rho[0] * np.pi * 0.01 ** 2 * 0.006 / mass, 1.0, delta=1e-12)

    def test_structured_grid_is_the_cylinder_with_cartesian_components(self):
        # The .vts points are P + r (cos theta e1 + sin theta e2) + z n (P = 0, n = y, e1 = x, e2 = n x e1 = -z), r
        # fastest, then theta, then z; its fields are the h5 file's (the same flat order); velocity_cartesian is
        # v_r e_r + v_theta e_theta + v_z n at each point. Round-off only (positions below 1.4e-2 m: 1e-15 m).
        arrays = read_vts(self.whole / "slices_000006.vts")
        with h5py.File(self.whole / "slices.h5", "r") as f:
            g = f["grid"]
            r, theta, z = g["r"][()], g["theta"][()], g["z"][()]
            frame = f["frames"]["000006"]
            rho, v = frame["density"][()].reshape(-1), frame["velocity"][()].reshape(-1, 3)
        zz, tt, rr = np.meshgrid(z, theta, r, indexing="ij")
        e1, e2, n = np.array([1.0, 0, 0]), np.array([0, 0, -1.0]), np.array([0, 1.0, 0])
        er = np.cos(tt.reshape(-1, 1)) * e1 + np.sin(tt.reshape(-1, 1)) * e2
        et = -np.sin(tt.reshape(-1, 1)) * e1 + np.cos(tt.reshape(-1, 1)) * e2
        points = rr.reshape(-1, 1) * er + zz.reshape(-1, 1) * n
        text = (self.whole / "slices_000006.vts").read_text()
        self.assertIn('WholeExtent="0 24 0 47 0 11"', text)
        np.testing.assert_array_equal(arrays["density"][:, 0], rho)
        cartesian = v[:, :1] * er + v[:, 1:2] * et + v[:, 2:] * n
        scale = np.abs(v).max()
        self.assertGreater(scale, 0.01)
        self.assertLess(np.abs(arrays["velocity_cartesian"] - cartesian).max(), 1e-12 * scale)
        self.assertIn("contact_stress_cartesian", arrays)
        self.assertLess(np.abs(arrays["Points"] - points).max(), 1e-15)

    def test_from_snapshots_and_after_a_resume_equal_in_line(self):
        run(["cg", "drum.yaml", "--from", "whole"], self.dir)
        run(["run", "drum.yaml", "-o", "stopped", "--steps", "9000"], self.dir)
        run(["resume", "stopped"], self.dir)
        for other in (self.whole / "cg_from_snapshots", self.dir / "stopped"):
            for name in DRUM_FILES:
                self.assertEqual((self.whole / name).read_bytes(), (other / name).read_bytes(), f"{other}: {name}")
            for name in ("rz.h5", "slices.h5", "annulus.h5", "profile.h5"):
                a, b = frames(self.whole / name), frames(other / name)
                self.assertEqual(a.keys(), b.keys(), name)
                for frame in a:
                    for field in a[frame]:
                        np.testing.assert_array_equal(a[frame][field], b[frame][field])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
