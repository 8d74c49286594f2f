"""A CSV time series ('energy_series', 'particle_trace', 'energy_balance'; docs/output-layout.md, "CSV")
as numpy columns with units."""
import csv
import pathlib
import re

import numpy as np

from .csv_units import DOCUMENTED_UNITS, INTEGER_COLUMNS
from .errors import UnreadableOutputError

# "time" or "time [s]": a name, then optionally a unit in square brackets.
_HEADER_CELL = re.compile(r"^\s*(?P<name>[^\[\]]*?)\s*(?:\[(?P<unit>[^\[\]]*)\])?\s*$")


def parse_header_cell(cell):
    """('time', 's') for 'time [s]'; ('time', None) for 'time'."""
    match = _HEADER_CELL.match(cell)
    if not match or not match.group("name"):
        raise ValueError(f"not a column header: {cell!r}")
    unit = match.group("unit")
    return match.group("name"), (unit.strip() if unit is not None else None)


class Series:
    """The columns of one CSV file: `series["time"]` is a numpy array (int64 for steps, ids and counts,
    float64 otherwise), `units["time"]` its unit (None if neither the header nor the documentation gives one)."""

    def __init__(self, path, columns, units):
        self.path = pathlib.Path(path)
        self.name = self.path.stem
        self._columns = columns
        self.units = units

    @property
    def columns(self):
        return list(self._columns)

    def __getitem__(self, name):
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"{self.path} has no column {name!r}; it has: {', '.join(self._columns)}") from None

    def __contains__(self, name):
        return name in self._columns

    def __len__(self):
        """The number of rows."""
        return len(next(iter(self._columns.values())))

    def __repr__(self):
        return f"<Series {self.path}: {len(self)} rows of {', '.join(self._columns)}>"


def read_series(path):
    path = pathlib.Path(path)
    text = path.read_text()
    # Rows are flushed whole, but a run killed during a write can leave a last line without its newline:
    # that row is incomplete, so it is not read.
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        raise UnreadableOutputError(f"{path} is empty: no header line")
    try:
        header = [parse_header_cell(cell) for cell in rows[0]]
    except ValueError as e:
        raise UnreadableOutputError(f"{path}: {e}") from None
    names = [name for name, _ in header]
    body = rows[1:]
    for line, row in enumerate(body, start=2):
        if len(row) != len(names):
            raise UnreadableOutputError(f"{path}, line {line}: {len(row)} values for {len(names)} columns")
    columns, units = {}, {}
    for k, (name, unit) in enumerate(header):
        dtype = np.int64 if name in INTEGER_COLUMNS else np.float64
        try:
            columns[name] = np.array([row[k] for row in body], dtype=dtype)
        except ValueError as e:
            raise UnreadableOutputError(f"{path}, column {name!r}: {e}") from None
        units[name] = unit if unit is not None else DOCUMENTED_UNITS.get(name)
    return Series(path, columns, units)
