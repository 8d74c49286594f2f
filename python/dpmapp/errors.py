"""The errors of the reader. Each message names the path it is about and, where the user chose a name,
the names that would have worked."""


class NotARunFolderError(FileNotFoundError):
    """The folder does not exist or lacks run.yaml, which every run writes before its first step."""


class UnknownOutputError(LookupError):
    """No output of the run has the name asked for; the message lists the ones it has."""


class UnreadableOutputError(ValueError):
    """The file exists but is not what its output writes: a foreign HDF5 file, a newer layout, a damaged CSV."""


def unknown_name(kind, name, folder, available):
    """An UnknownOutputError that lists what the folder does have."""
    listed = ", ".join(repr(a) for a in available) if available else "none"
    return UnknownOutputError(f"{folder} has no {kind} named {name!r}; it has: {listed}")
