"""A run folder (docs/restart.md, "The run folder"): the case as given and as run, summary.json, and the
files of the case's outputs, found by name."""
import json
import pathlib

from .errors import NotARunFolderError, UnknownOutputError, unknown_name
from .series import read_series
from .snapshots import SnapshotFile

# run.yaml is written before the first step, so it marks a run folder also while the run goes on
# (summary.json comes at the end, at a stop, or on a signal).
MARKER = "run.yaml"

# The outputs' types (docs/output-layout.md), by the reader that reads their files, and the file name
# extension their default names have.
SNAPSHOT_TYPES, SNAPSHOT_EXTENSION = {"hdf5"}, ".h5"
SERIES_TYPES, SERIES_EXTENSION = {"particle_trace", "energy_series", "energy_balance"}, ".csv"


def open_run(folder):
    """The run in `folder` (what `dpmapp run -o folder` wrote)."""
    return Run(folder)


def _pick(kind, name, files, folder):
    """The file of `files` whose stem or full name is `name`; with name None, the only one."""
    stems = [f.stem for f in files]
    if name is None:
        if len(files) == 1:
            return files[0]
        listed = ", ".join(repr(s) for s in stems) if stems else "none"
        raise UnknownOutputError(f"{folder} has {len(files)} {kind}s, so name one; it has: {listed}")
    for f in files:
        if name in (f.stem, f.name):
            return f
    raise unknown_name(kind, name, folder, stems)


class Run:
    def __init__(self, folder):
        self.folder = pathlib.Path(folder)
        if not self.folder.is_dir():
            raise NotARunFolderError(f"{self.folder} is not a folder")
        if not (self.folder / MARKER).is_file():
            raise NotARunFolderError(f"{self.folder} is not a dpmapp run folder: it has no {MARKER}, which every "
                                     f"run writes before its first step")

    # --- the case -------------------------------------------------------------------------------------

    @property
    def case_file(self):
        """case.yaml or case.xml: the case file as given, byte for byte."""
        for name in ("case.yaml", "case.xml"):
            if (self.folder / name).is_file():
                return self.folder / name
        raise NotARunFolderError(f"{self.folder} has no case.yaml or case.xml")

    @property
    def case_text(self):
        return self.case_file.read_text()

    @property
    def effective_case(self):
        """run.yaml parsed (needs pyyaml): the case tree with every default written out. Quantities keep
        the units they were written with, as strings ('0.005 s')."""
        try:
            import yaml
        except ImportError:
            raise ImportError("run.effective_case needs pyyaml: pip install pyyaml (or dpmapp[yaml])") from None
        return yaml.safe_load((self.folder / MARKER).read_text())

    # --- the run's record -----------------------------------------------------------------------------

    @property
    def summary(self):
        """summary.json as a dict: status, times, particle counts, the energy balance, cost, segments."""
        path = self.folder / "summary.json"
        if not path.is_file():
            raise FileNotFoundError(f"{path} does not exist yet: the run is still going, or was killed "
                                    f"(SIGKILL) before it could write one")
        return json.loads(path.read_text())

    # --- outputs ---------------------------------------------------------------------------------------

    def _files(self, types, extension):
        """The files of the outputs of these types: those run.yaml names (a case may give any file name;
        read only with pyyaml), and every file with the extension of the default names (so also the files
        of an output that a restart switched off, which the new run.yaml no longer lists)."""
        found = {p for p in self.folder.glob("*" + extension) if p.is_file()}
        try:
            outputs = self.effective_case.get("outputs") or []
        except ImportError:
            outputs = []
        for output in outputs:
            if output.get("type") in types and (self.folder / str(output.get("file"))).is_file():
                found.add(self.folder / output["file"])
        return sorted(found)

    @property
    def snapshot_names(self):
        """The names of the HDF5 outputs: their file names without the extension ('particles')."""
        return [p.stem for p in self._files(SNAPSHOT_TYPES, SNAPSHOT_EXTENSION)]

    @property
    def series_names(self):
        """The names of the CSV outputs: their file names without the extension ('energy', 'trace', ...)."""
        return [p.stem for p in self._files(SERIES_TYPES, SERIES_EXTENSION)]

    def snapshots(self, name=None):
        """The HDF5 output `name` ('particles' or 'particles.h5'; None if the run has only one)."""
        files = self._files(SNAPSHOT_TYPES, SNAPSHOT_EXTENSION)
        return SnapshotFile(_pick("HDF5 snapshot output", name, files, self.folder))

    def snapshot(self, index, name=None):
        """Snapshot `index` (negative: from the end) of the HDF5 output `name`."""
        return self.snapshots(name)[index]

    def series(self, name):
        """The CSV output `name` ('energy' or 'energy.csv') as numpy columns with units."""
        files = self._files(SERIES_TYPES, SERIES_EXTENSION)
        return read_series(_pick("CSV series", name, files, self.folder))

    def __repr__(self):
        return f"<Run {self.folder}>"

