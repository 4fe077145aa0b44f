"""Run under pvbatch (etc/paraview/pvbatch): opens a case through the tutorials' ParaView
view (etc/paraview/namiView.py) and checks what ParaView sees against what the case holds:
  pvbatch checkCase.py CASE IMAGE.png POINTS FLUID STEPS GAUGES
POINTS/FLUID: particles (all / water) in the last time folder; STEPS: time folders;
GAUGES: gauge markers expected. Renders the last step to IMAGE.png and checks the image
is not blank. Prints 'N passed, M failed'; exit 1 on a failure.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "paraview"))
from namiView import show_case  # noqa: E402
from paraview import simple  # noqa: E402

case, image = sys.argv[1], sys.argv[2]
points, fluid, steps, gauges = (int(v) for v in sys.argv[3:7])
passed, failed = 0, 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL " + what)


view = simple.CreateView("RenderView")
view.ViewSize = [1200, 400]
o = show_case(case, view)
check(len(o["times"]) == steps, f"{len(o['times'])} time steps, want {steps}")
info = o["particles"].GetDataInformation()
check(info.GetNumberOfPoints() == points, f"{info.GetNumberOfPoints()} points at the last step, want {points}")
arrays = sorted(o["particles"].PointData.keys())
for name in ("density", "id", "mass", "pressure", "type", "velocity"):
    check(name in arrays, f"point array '{name}' missing (have {arrays})")
nw = o["water"].GetDataInformation().GetNumberOfPoints()
check(nw == fluid, f"water shows {nw} particles, want {fluid}")
ns = o["walls"].GetDataInformation().GetNumberOfPoints()
check(ns == points - fluid, f"walls show {ns} particles, want {points - fluid}")
check("geometry" in o and o["geometry"].GetDataInformation().GetNumberOfCells() > 0, "no wall outlines")
check(len(o["gauges"]) == gauges, f"{len(o['gauges'])} gauge markers, want {gauges}")

simple.SaveScreenshot(image, view, ImageResolution=[1200, 400])
check(os.path.exists(image) and os.path.getsize(image) > 5000, f"{image} not written or nearly empty")
if os.path.exists(image):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(image)
    r.Update()
    pixels = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())
    colours = len({tuple(p[:3]) for p in pixels[:: max(1, len(pixels) // 20000)]})
    check(colours > 20, f"the image has {colours} colours: nothing drawn?")

print(f"{passed} passed, {failed} failed")
sys.stdout.flush()
# Debian's pvbatch 5.11 under Xvfb/Mesa may crash while tearing down its render window at
# exit (SIGSEGV after the script has finished): leave without the teardown.
os._exit(1 if failed else 0)
