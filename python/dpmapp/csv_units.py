"""Units of the CSV columns that dpmapp's writers name without one (library/io/csv_outputs.cpp).

The headers today are bare names (`time`, `translational_energy`); these units are the ones
docs/output-layout.md ("CSV") and docs/energy-balance.md give for them. A header of the form
`name [unit]` overrides this table, so the reader keeps working, and gets the writer's own unit, once the
writers put units into their headers. A column in neither has the unit None.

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
    "work_by_walls", "inserted", "removed", "periodic_wrapping", "at_start", "balance_error")}

# One table for the three outputs: no column name means different things in two of them.
DOCUMENTED_UNITS = {**_COMMON, **_PARTICLE_TRACE, **_ENERGY_SERIES, **_ENERGY_BALANCE}
