"""A snapshot as the particle table that dpmapp's `from_file` insertion reads (docs/protocol.md, "Preparing a
scene once"): a packing settled in one run becomes the start of others."""
import numpy as np

_COLUMNS = ["x [m]", "y [m]", "z [m]", "radius [m]", "vx [m/s]", "vy [m/s]", "vz [m/s]",
            "wx [rad/s]", "wy [rad/s]", "wz [rad/s]", "species [1]"]


def write_particle_table(snapshot, path, free_only=True):
    """Writes the snapshot's particles to `path` as CSV: position, radius, velocity, angular velocity and the
    species index. Held particles (a rough base: `motion` >= 0) are left out unless free_only is False, since
    the case that reads the table makes its own base. Returns the number of rows written."""
    keep = np.ones(len(snapshot), dtype=bool)
    if free_only and "motion" in snapshot:
        keep = np.asarray(snapshot.motion) < 0
    table = np.column_stack([np.asarray(snapshot.position)[keep], np.asarray(snapshot.radius)[keep],
                             np.asarray(snapshot.velocity)[keep], np.asarray(snapshot.angular_velocity)[keep]])
    species = np.asarray(snapshot.species)[keep]
    with open(path, "w") as out:
        out.write(",".join(_COLUMNS) + "\n")
        for row, s in zip(table, species):
            out.write(",".join(repr(float(v)) for v in row) + f",{int(s)}\n")
    return int(keep.sum())
