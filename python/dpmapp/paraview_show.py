"""Show a dpmapp run in ParaView in one command: the particles as spheres of their own radius, coloured by
speed, and the walls, at one moment of the run (the last, unless --time says otherwise).

    pvpython python/dpmapp/paraview_show.py RUN_FOLDER                       # an interactive window
    pvpython --force-offscreen-rendering python/dpmapp/paraview_show.py RUN_FOLDER --screenshot out.png

It reads the VTK series of the run's 'vtk' output (particles.pvd, walls.pvd: docs/output-layout.md), so the
case needs one. The time slider of the window steps through the series.

Only show() needs ParaView: the rest runs in any Python, so the tests check it without ParaView.
"""
import argparse
import pathlib
import sys

# The VTK sphere glyph has radius 0.5, so a scale factor of 2 x radius draws each particle at its size.
SPHERE_SCALE_FACTOR = 2.0
SPHERE_RESOLUTION = 16  # facets around a sphere: round enough for a picture, cheap for 10^5 particles
WALL_OPACITY = 0.3  # see-through, so that walls in front do not hide the particles
WALL_COLOUR = [0.75, 0.75, 0.8]


def find_series(folder):
    """The .pvd series to show: {'particles': path, 'walls': path or None}. Raises ValueError, saying
    why, for a folder that is not a run folder or has no particle series."""
    folder = pathlib.Path(folder)
    if not (folder / "run.yaml").is_file():
        raise ValueError(f"{folder} is not a dpmapp run folder (it has no run.yaml)")
    particles = folder / "particles.pvd"
    if not particles.is_file():
        raise ValueError(f"{folder} has no particles.pvd: the case needs a 'vtk' output with particles: true")
    walls = folder / "walls.pvd"
    return {"particles": particles, "walls": walls if walls.is_file() else None}


def time_values(timestep_values):
    """A reader's TimestepValues as a list of floats: ParaView gives a sequence, one number for a series
    of one snapshot, or None for data without time."""
    if timestep_values is None:
        return []
    try:
        return [float(t) for t in timestep_values]
    except TypeError:
        return [float(timestep_values)]


def pick_time(times, wanted):
    """The time of the series closest to `wanted` (None: the last)."""
    if not times:
        return None
    if wanted is None:
        return times[-1]
    return min(times, key=lambda t: abs(t - wanted))


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description="Show a dpmapp run in ParaView: particles as spheres, walls.")
    parser.add_argument("run_folder", type=pathlib.Path, help="the run folder (dpmapp run -o FOLDER)")
    parser.add_argument("--time", type=float, default=None,
                        help="simulated time to show, in s (the nearest snapshot; default: the last)")
    parser.add_argument("--color-by", default="velocity",
                        help="particle array to colour by (magnitude for vectors; default: velocity)")
    parser.add_argument("--screenshot", type=pathlib.Path, default=None,
                        help="write a PNG and exit instead of opening a window")
    parser.add_argument("--resolution", type=int, nargs=2, default=[1280, 960], metavar=("WIDTH", "HEIGHT"),
                        help="screenshot size in pixels")
    return parser.parse_args(argv)


def _camera_from_front(view, bounds):
    """Look at the scene from the front (−y), a little from above and the side, with z up: gravity in
    dpmapp cases usually points along −z."""
    centre = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]
    size = max(bounds[2 * k + 1] - bounds[2 * k] for k in range(3)) or 1.0
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.8 * size, centre[1] - 2.0 * size, centre[2] + 1.0 * size]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()  # keeps the direction, moves in or out until everything is in the picture


def show(series, time=None, color_by="velocity", screenshot=None, resolution=(1280, 960)):
    try:
        from paraview import simple  # here, not at the top: pvpython has it, a plain Python does not
    except ImportError:
        raise ImportError("paraview_show.py needs ParaView's Python: run it with pvpython") from None

    view = simple.GetActiveViewOrCreate("RenderView")
    particles = simple.PVDReader(registrationName="particles", FileName=str(series["particles"]))
    spheres = simple.Glyph(registrationName="particle spheres", Input=particles, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = SPHERE_SCALE_FACTOR
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.GlyphMode = "All Points"  # the default draws only a sample of the points
    spheres.GlyphType.ThetaResolution = SPHERE_RESOLUTION
    spheres.GlyphType.PhiResolution = SPHERE_RESOLUTION
    sphere_display = simple.Show(spheres, view)
    simple.ColorBy(sphere_display, ("POINTS", color_by, "Magnitude"))
    sphere_display.SetScalarBarVisibility(view, True)

    if series["walls"] is not None:
        walls = simple.PVDReader(registrationName="walls", FileName=str(series["walls"]))
        wall_display = simple.Show(walls, view)
        # Solid colour. (ColorBy(display, None) fails in ParaView 5.11 on a display that was never coloured.)
        wall_display.ColorArrayName = ["CELLS", ""]
        wall_display.DiffuseColor = WALL_COLOUR
        wall_display.Opacity = WALL_OPACITY

    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    shown = pick_time(time_values(particles.TimestepValues), time)
    if shown is not None:
        scene.AnimationTime = shown
    spheres.UpdatePipeline(shown if shown is not None else 0.0)
    sphere_display.RescaleTransferFunctionToDataRange(False, True)
    _camera_from_front(view, spheres.GetDataInformation().GetBounds())

    if screenshot is not None:
        simple.SaveScreenshot(str(screenshot), view, ImageResolution=list(resolution))
        print(f"wrote {screenshot} (t = {shown} s)")
    else:
        simple.Render(view)
        simple.Interact(view)


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    try:
        series = find_series(args.run_folder)
    except ValueError as e:
        print(f"paraview_show: {e}", file=sys.stderr)
        return 2
    try:
        show(series, time=args.time, color_by=args.color_by, screenshot=args.screenshot, resolution=args.resolution)
    except ImportError as e:
        print(f"paraview_show: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    status = main()
    # Only errors exit through sys.exit: after rendering, it makes pvpython 5.11 crash in its teardown (X
    # error, or SIGSEGV) and fail; leaving the script normally exits with 0.
    if status:
        sys.exit(status)
