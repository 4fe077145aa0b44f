# ParaView state of this case (etc/paraview/namiView.py): water coloured by |velocity|,
# walls grey, wall outlines, gauges.  paraview --script=paraviewState.py,  or without a
# window:  $NAMI_DIR/etc/paraview/pvbatch paraviewState.py view.png
# (Not named paraview.py: that would hide ParaView's own paraview package.)
import os
import sys

case = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()
sys.path.insert(0, os.path.join(os.environ.get("NAMI_DIR") or os.path.join(case, "..", ".."), "etc", "paraview"))
from namiView import run_state  # noqa: E402

run_state(case, sys.argv[1:])
