# (Not named paraview.py: that would hide ParaView's own paraview package.)
# ParaView state of this case: particles coloured by |velocity|, walls grey, wall outlines,
# gauges.   paraview --script=paraviewState.py   or   pvbatch paraviewState.py [image.png]
import os
import sys

case = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()
nami = os.environ.get("NAMI_DIR") or os.path.join(case, "..", "..")
sys.path.insert(0, os.path.join(nami, "etc", "paraview"))
from namiView import show_case  # noqa: E402

view = None
if len(sys.argv) > 1:  # pvbatch: render at the image's size
    from paraview import simple
    view = simple.CreateView("RenderView")
    view.ViewSize = [1600, 500]
objects = show_case(case, view)
if len(sys.argv) > 1:  # pvbatch paraviewState.py out.png
    from paraview import simple
    simple.SaveScreenshot(sys.argv[1], objects["view"], ImageResolution=[1600, 500])
    print("wrote " + sys.argv[1])
    sys.stdout.flush()
    os._exit(0)  # pvbatch 5.11 under Xvfb may crash tearing its window down; the image is done
