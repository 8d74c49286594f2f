"""Read a dpmapp run folder into numpy arrays with units.

    import dpmapp
    run = dpmapp.open_run("settling_output")
    print(run.summary["status"], run.snapshot_names, run.series_names)
    s = run.snapshot(-1)                      # the last snapshot of the run's only HDF5 output
    print(s.time, s.position.shape, s.units["position"])
    energy = run.series("energy")             # energy.csv
    print(energy["time"], energy.units["translational_energy"])

The files and their layout: docs/output-layout.md in the dpmapp repository.
"""
from .errors import NotARunFolderError, UnknownOutputError, UnreadableOutputError
from .particle_table import write_particle_table
from .run_folder import Run, open_run
from .series import Series, read_series
from .snapshots import ArrayGroup, Snapshot, SnapshotFile

__version__ = "0.1.0"
__all__ = ["open_run", "Run", "SnapshotFile", "Snapshot", "ArrayGroup", "Series", "read_series",
           "NotARunFolderError", "UnknownOutputError", "UnreadableOutputError", "write_particle_table"]
