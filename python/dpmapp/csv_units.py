"""Units of dpmapp's CSV columns (library/io/csv_outputs.cpp), for headers that do not give them.

dpmapp writes every header cell as `name [unit]` (docs/output-layout.md, "CSV"), and the reader takes the
unit from there. Files from dpmapp versions whose headers were bare names (`time`, `translational_energy`),
or written by hand, fall back on this table: the units docs/output-layout.md gives. A column in neither has
the unit None. tests/cli/test_csv_units.py checks that the writers' units are these.

Integer columns (steps, ids, counts) are read as int64, so that large ids and counts stay exact.
"""

INTEGER_COLUMNS = {"step", "id", "contacts", "particles", "candidate_pairs"}

_COMMON = {"step": "1", "time": "s"}

_PARTICLE_TRACE = {
    "id": "1",
    **{c: "m" for c in ("x", "y", "z")},
    **{c: "m/s" for c in ("vx", "vy", "vz")},
    **{c: "rad/s" for c in ("wx", "wy", "wz")},
    **{c: "N" for c in ("fx", "fy", "fz")},
    **{c: "N m" for c in ("tx", "ty", "tz")},
    "radius": "m",
}

_ENERGY_SERIES = {
    "translational_energy": "J",
    "rotational_energy": "J",
    "contacts": "1",
    "particles": "1",
    "candidate_pairs": "1",
}

# energy_balance: every column but step and time is an energy.
_ENERGY_BALANCE = {c: "J" for c in (
    "kinetic", "potential", "stored_normal", "stored_adhesion", "stored_tangential", "stored_rolling",
    "stored_torsion", "dissipated_normal", "dissipated_tangential", "dissipated_rolling", "dissipated_torsion",
    "work_by_walls", "work_by_held_particles", "inserted", "removed", "periodic_wrapping", "gravity_switch",
    "at_start", "balance_error")}

# One table for the three outputs: no column name means different things in two of them.
DOCUMENTED_UNITS = {**_COMMON, **_PARTICLE_TRACE, **_ENERGY_SERIES, **_ENERGY_BALANCE}
