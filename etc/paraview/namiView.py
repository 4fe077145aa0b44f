"""NamiSPH's ParaView view of a case (ParaView's Python: paraview, pvpython, pvbatch).

show_case(case) opens <case>/particles.pvd (every time folder), shows the water coloured
by velocity magnitude and the wall particles in grey, the wall outlines of
0/geometry.vtp, and the gauges as markers at the still-water level (read from the gauge
table's header), in a 2-D view of the x-z plane. It returns the pipeline objects, so a
script (or a test) can inspect them. Each tutorial's paraviewState.py calls it:

    paraview --script=paraviewState.py     (the GUI)
    pvbatch paraviewState.py [out.png]     (no window: renders the last time step)
"""
import os
import re
import sys

from paraview import simple as pv


def gauge_points(case):
    """[(name, x, level)] from the first gauge table of postProcessing/ found."""
    base = os.path.join(case, "postProcessing")
    if not os.path.isdir(base):
        return []
    for name in sorted(os.listdir(base)):
        folder = os.path.join(base, name)
        for start in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            path = os.path.join(folder, start, "surfaceElevation.dat")
            if not os.path.exists(path):
                continue
            level, gauges = 0.0, []
            with open(path) as f:
                for line in f:
                    if not line.startswith("#"):
                        break
                    m = re.search(r"above stillWaterLevel (\S+)", line)
                    if m:
                        level = float(m.group(1))
                    m = re.match(r"# gauge (\S+) x (\S+)", line)
                    if m:
                        gauges.append((m.group(1), float(m.group(2))))
            return [(g, x, level) for g, x in gauges]
    return []


def show_case(case, view=None):
    case = os.path.abspath(case)
    index = os.path.join(case, "particles.pvd")
    if not os.path.exists(index):
        raise RuntimeError(index + ": not found (run waveSPH, or particleGen, first)")
    view = view or pv.GetActiveViewOrCreate("RenderView")
    objects = {"view": view}

    particles = pv.PVDReader(registrationName="particles", FileName=index)
    objects["particles"] = particles
    water = pv.Threshold(registrationName="water", Input=particles)
    water.Scalars = ["POINTS", "type"]
    water.LowerThreshold, water.UpperThreshold = 0, 0
    walls = pv.Threshold(registrationName="walls", Input=particles)
    walls.Scalars = ["POINTS", "type"]
    walls.LowerThreshold, walls.UpperThreshold = 1, 2
    objects.update(water=water, walls=walls)

    wd = pv.Show(water, view)
    wd.SetRepresentationType("Points")
    wd.PointSize = 3
    pv.ColorBy(wd, ("POINTS", "velocity", "Magnitude"))
    lut = pv.GetColorTransferFunction("velocity")
    lut.ApplyPreset("Turbo", True)
    wd.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "|velocity|", "[m/s]"
    sd = pv.Show(walls, view)
    sd.SetRepresentationType("Points")
    sd.PointSize = 3
    sd.ColorArrayName = ["POINTS", ""]
    sd.AmbientColor = sd.DiffuseColor = [0.55, 0.55, 0.55]

    outline = os.path.join(case, "0", "geometry.vtp")
    if os.path.exists(outline):
        geometry = pv.XMLPolyDataReader(registrationName="geometry", FileName=[outline])
        gd = pv.Show(geometry, view)
        gd.ColorArrayName = ["POINTS", ""]
        gd.AmbientColor = gd.DiffuseColor = [0.1, 0.1, 0.1]
        gd.LineWidth = 2
        objects["geometry"] = geometry

    markers = []
    for name, x, level in gauge_points(case):
        marker = pv.Sphere(registrationName="gauge " + name, Center=[x, 0, level], Radius=0.03)
        md = pv.Show(marker, view)
        md.AmbientColor = md.DiffuseColor = [0.85, 0.1, 0.1]
        label = pv.Text(registrationName="label " + name, Text=name)
        ld = pv.Show(label, view)
        ld.TextPropMode = "Billboard 3D Text"
        ld.BillboardPosition = [x, 0, level + 0.08]
        ld.FontSize = 12
        ld.Color = [0.85, 0.1, 0.1]
        markers.append(marker)
    objects["gauges"] = markers

    # The last time step, colours over its speeds.
    times = particles.TimestepValues
    times = [times] if isinstance(times, (int, float)) else list(times)
    objects["times"] = times
    if times:
        scene = pv.GetAnimationScene()
        scene.UpdateAnimationUsingDataTimeSteps()
        scene.AnimationTime = times[-1]
        view.ViewTime = times[-1]
    wd.RescaleTransferFunctionToDataRange(False, True)
    bar.WindowLocation = "Any Location"
    bar.Position, bar.ScalarBarLength = [0.92, 0.15], 0.7
    bar.TitleFontSize = bar.LabelFontSize = 10

    # The x-z plane seen from -y, z up, fitted to the tank (after a first render, which
    # would reset the camera).
    pv.Render(view)
    x0, x1, _, _, z0, z1 = particles.GetDataInformation().GetBounds()
    width, height = x1 - x0, z1 - z0
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [0.5 * (x0 + x1), 0, 0.5 * (z0 + z1)]
    view.CameraPosition = [0.5 * (x0 + x1), -10 * max(width, height), 0.5 * (z0 + z1)]
    view.CameraViewUp = [0, 0, 1]
    w, h = view.ViewSize if view.ViewSize[0] > 0 else (1600, 500)
    view.CameraParallelScale = 0.55 * max(height, width * h / (0.88 * w))
    pv.Render(view)
    return objects


def run_state(case, argv):
    """A tutorial's paraviewState.py: in the GUI (no arguments) it sets up the view; under
    pvbatch with an image name it renders the last step to that PNG and leaves."""
    if not argv:
        return show_case(case)
    view = pv.CreateView("RenderView")
    view.ViewSize = [1600, 500]
    objects = show_case(case, view)
    pv.SaveScreenshot(argv[0], objects["view"], ImageResolution=[1600, 500])
    print("wrote " + argv[0])
    sys.stdout.flush()
    os._exit(0)  # pvbatch 5.11 under Xvfb may crash tearing its window down; the image is done
