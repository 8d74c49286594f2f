"""The HDF5 snapshot file of an 'hdf5' output (layout: docs/output-layout.md, "HDF5").

The file is opened for each read and closed again, never kept open: the run appends to it between reads,
and a reader sees the snapshots that were complete when it opened the file. `len(file)` is the length of
/time at the moment SnapshotFile was made; make a new one (run.snapshots(...)) to see snapshots written since.
"""
import pathlib

import h5py

from .errors import UnreadableOutputError

FORMAT = "dpmapp-snapshots"
KNOWN_LAYOUT_VERSION = 1


def _text(value):
    """An HDF5 string attribute as str (h5py gives str for variable-length UTF-8, bytes for fixed-length)."""
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


class ArrayGroup:
    """The datasets of one HDF5 group as numpy arrays, each with its unit and description.

    Arrays are reached as attributes (`s.position`) or by name (`s["position"]`); `units[name]` is the
    dataset's `unit` attribute ("m", "m/s", ..., "1" for numbers without a unit)."""

    def __init__(self, arrays, units, descriptions):
        self._arrays = dict(arrays)
        self.units = dict(units)
        self.descriptions = dict(descriptions)

    @property
    def names(self):
        return list(self._arrays)

    def __getitem__(self, name):
        try:
            return self._arrays[name]
        except KeyError:
            raise KeyError(f"no dataset {name!r}; there are: {', '.join(self._arrays)}") from None

    def __getattr__(self, name):
        # Only called when normal lookup fails: the datasets appear as attributes.
        arrays = self.__dict__.get("_arrays", {})
        if name in arrays:
            return arrays[name]
        raise AttributeError(f"{type(self).__name__} has no attribute or dataset {name!r}; datasets: "
                             f"{', '.join(arrays)}")

    def __contains__(self, name):
        return name in self._arrays

    def __len__(self):
        """The number of rows: particles, or contacts."""
        return len(next(iter(self._arrays.values()))) if self._arrays else 0

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._arrays))


class Snapshot(ArrayGroup):
    """One snapshot: its particles (`id`, `species`, `radius`, `mass`, `moment_of_inertia`, `position`,
    `velocity`, `angular_velocity`, `force`, `torque`), rows in storage order (match snapshots by `id`), its
    contacts (an ArrayGroup, or None if the output was written with `contacts: false`) and its walls (an
    ArrayGroup, one row per wall of the case: `reference`, `velocity`, `force`, ...; None in files written
    before walls were recorded)."""

    def __init__(self, index, time, step, arrays, units, descriptions, contacts, walls=None):
        super().__init__(arrays, units, descriptions)
        self.index = index
        self.time = time
        self.step = step
        self.contacts = contacts
        self.walls = walls

    def __repr__(self):
        contacts = "no contacts" if self.contacts is None else f"{len(self.contacts)} contacts"
        return f"<Snapshot {self.index}: t = {self.time:g} s, step {self.step}, {len(self)} particles, {contacts}>"


def _read_group(group):
    arrays, units, descriptions = {}, {}, {}
    for name, item in group.items():
        if isinstance(item, h5py.Dataset):
            arrays[name] = item[()]
            units[name] = _text(item.attrs.get("unit", ""))
            descriptions[name] = _text(item.attrs.get("description", ""))
    return arrays, units, descriptions


class SnapshotFile:
    """The snapshots of one 'hdf5' output: `times` (s) and `steps`, one entry per complete snapshot;
    `file[k]` reads snapshot k (negative k counts from the end). `case_text`, `case_format`, `case_path`
    and `effective_case_text` (`effective_case` parsed) are the case the file records (None without one)."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.name = self.path.stem
        with self._open() as f:
            fmt = _text(f.attrs.get("format", ""))
            if fmt != FORMAT:
                raise UnreadableOutputError(f"{self.path} is not a dpmapp snapshot file (format {fmt!r}, "
                                            f"expected {FORMAT!r})")
            self.layout_version = int(f.attrs["layout_version"])
            if self.layout_version > KNOWN_LAYOUT_VERSION:
                raise UnreadableOutputError(f"{self.path} has layout_version {self.layout_version}; this reader "
                                            f"knows up to {KNOWN_LAYOUT_VERSION}: update the dpmapp package")
            self.dpmapp_version = _text(f.attrs.get("dpmapp_version", ""))
            self.dpmapp_git_revision = _text(f.attrs.get("dpmapp_git_revision", ""))
            # /time and /step are extended after a snapshot is complete: they list exactly the complete ones.
            self.times = f["time"][()]
            self.steps = f["step"][()]
            self.time_unit = _text(f["time"].attrs.get("unit", ""))
            # The case that ran (/case), copied from the run folder when the file was created; None in files
            # without it (older ones, or runs not started by `dpmapp run`).
            case = f.get("case")
            attrs = case.attrs if case is not None else {}
            self.case_text = _text(attrs["text"]) if "text" in attrs else None
            self.case_format = _text(attrs["format"]) if "format" in attrs else None
            self.case_path = _text(attrs["path"]) if "path" in attrs else None
            self.effective_case_text = _text(attrs["effective"]) if "effective" in attrs else None

    @property
    def effective_case(self):
        """The effective case stored in the file, parsed (needs pyyaml); None if the file has none."""
        if self.effective_case_text is None:
            return None
        try:
            import yaml
        except ImportError:
            raise ImportError("effective_case needs pyyaml: pip install pyyaml (or dpmapp[yaml])") from None
        return yaml.safe_load(self.effective_case_text)

    def _open(self):
        try:
            return h5py.File(self.path, "r")
        except OSError as e:
            raise UnreadableOutputError(f"cannot read {self.path} as HDF5: {e}") from None

    def __len__(self):
        return len(self.times)

    def __iter__(self):
        return (self[k] for k in range(len(self)))

    def __getitem__(self, index):
        count = len(self)
        k = index + count if index < 0 else index
        if not 0 <= k < count:
            raise IndexError(f"snapshot {index} out of range: {self.path} has {count} complete snapshots")
        with self._open() as f:
            group = f["snapshots"][f"{k:06d}"]
            arrays, units, descriptions = _read_group(group)
            contacts = ArrayGroup(*_read_group(group["contacts"])) if "contacts" in group else None
            walls = ArrayGroup(*_read_group(group["walls"])) if "walls" in group else None
            return Snapshot(k, float(group.attrs["time"]), int(group.attrs["step"]), arrays, units, descriptions,
                            contacts, walls)

    def __repr__(self):
        return f"<SnapshotFile {self.path}: {len(self)} snapshots>"
