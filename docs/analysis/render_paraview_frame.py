#!/usr/bin/pvbatch
"""Draws one frame of a run's VTK files (run.vtk_every_s) in ParaView itself,
through its Python batch shell: the three collections opened, the discs as Point
Gaussian circles of their radius_m, the bonds coloured by failure_mode
(intact grey, tensile vermilion, shear-compression blue, shear-tension green:
the pictures' palette), the tools dark. Needs Debian's paraview (its pvbatch)
and, without a display, xvfb-run:
  xvfb-run -a pvbatch docs/analysis/render_paraview_frame.py RESULTS_DIR OUT.png [FRAME]
FRAME is the frame's index in the collections (default: the last)."""
import sys

from paraview.simple import (GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, PVDReader,
                             Render, SaveScreenshot, Show)

folder, out = sys.argv[1], sys.argv[2]
discs = PVDReader(FileName=f"{folder}/discs.pvd")
bonds = PVDReader(FileName=f"{folder}/bonds.pvd")
tools = PVDReader(FileName=f"{folder}/tools.pvd")
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
times = discs.TimestepValues
scene.AnimationTime = times[int(sys.argv[3]) if len(sys.argv) > 3 else -1]

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [2400, 800]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
try:  # ParaView 5.10 on: a background of its own, not the palette's
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

disc_display = Show(discs, view)
disc_display.SetRepresentationType("Point Gaussian")
disc_display.ShaderPreset = "Plain circle"
disc_display.ScaleByArray = 1
disc_display.SetScaleArray = ["POINTS", "radius_m"]
disc_display.UseScaleFunction = 0  # the radius itself, not mapped through a transfer function
disc_display.GaussianRadius = 1.0
disc_display.ColorArrayName = ["POINTS", ""]
disc_display.AmbientColor = disc_display.DiffuseColor = [0.86, 0.86, 0.86]

bond_display = Show(bonds, view)
bond_display.ColorArrayName = ["CELLS", "failure_mode"]
modes = GetColorTransferFunction("failure_mode")
modes.InterpretValuesAsCategories = 1
modes.Annotations = ["0", "intact", "1", "tensile", "2", "shear-compression", "3", "shear-tension"]
modes.IndexedColors = [0.55, 0.55, 0.55, 0.84, 0.37, 0.0, 0.0, 0.45, 0.70, 0.0, 0.62, 0.45]
bond_display.LookupTable = modes
bond_display.LineWidth = 1.5

tool_display = Show(tools, view)
tool_display.ColorArrayName = ["POINTS", ""]
tool_display.AmbientColor = tool_display.DiffuseColor = [0.22, 0.27, 0.36]

# The bed fills the picture, with room above it for the heave and the shanks.
Render(view)  # the first render resets the camera: set it after
x0, x1, y0, y1, _, _ = discs.GetDataInformation().GetBounds()
view.CameraParallelProjection = 1
view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1) + 0.04, 0.0]
view.CameraPosition = [0.5 * (x0 + x1), 0.5 * (y0 + y1) + 0.04, 1.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
aspect = view.ViewSize[0] / view.ViewSize[1]
view.CameraParallelScale = max(0.5 * (y1 - y0) + 0.05, 0.51 * (x1 - x0) / aspect)
Render(view)
SaveScreenshot(out, view, ImageResolution=[1800, 600], **({"Quality": 80} if out.endswith(".jpg") else {}))
print(f"{out}: frame at t = {scene.AnimationTime:.4f} s")
