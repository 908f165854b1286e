#!/usr/bin/python3
"""Draws one frame of a run's VTK files (run.vtk_every_s) with VTK, as
ParaView would show it: the discs as grey circles, the intact bonds thin
grey, the broken ones coloured by failure mode (tensile vermilion, shear-
compression blue, shear-tension green, the pictures' palette), the tools
dark. Needs Debian's python3-vtk9 and, without a display, xvfb-run:
  xvfb-run -a docs/analysis/render_vtk_frame.py RESULTS_DIR OUT.png|OUT.jpg [FRAME]
FRAME is the frame's index in the collections (default: the last)."""
import sys
import xml.etree.ElementTree as ET

import vtk

folder, out = sys.argv[1], sys.argv[2]


def frame_file(what):
    files = [d.get("file") for d in ET.parse(f"{folder}/{what}.pvd").getroot().iter("DataSet")]
    return f"{folder}/{files[int(sys.argv[3]) if len(sys.argv) > 3 else -1]}"


def read(what):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(frame_file(what))
    reader.Update()
    return reader.GetOutput()


renderer = vtk.vtkRenderer()
renderer.SetBackground(1, 1, 1)

discs = read("discs")
discs.GetPointData().SetActiveScalars("radius_m")
circle = vtk.vtkRegularPolygonSource()
circle.SetNumberOfSides(16)
circle.SetRadius(1.0)
glyph = vtk.vtkGlyph3D()
glyph.SetInputData(discs)
glyph.SetSourceConnection(circle.GetOutputPort())
glyph.SetScaleModeToScaleByScalar()
glyph.SetScaleFactor(1.0)
disc_mapper = vtk.vtkPolyDataMapper()
disc_mapper.SetInputConnection(glyph.GetOutputPort())
disc_mapper.ScalarVisibilityOff()
disc_actor = vtk.vtkActor()
disc_actor.SetMapper(disc_mapper)
disc_actor.GetProperty().SetColor(0.86, 0.86, 0.86)
renderer.AddActor(disc_actor)

bonds = read("bonds")
colours = {0: (0.55, 0.55, 0.55), 1: (0.84, 0.37, 0.0), 2: (0.0, 0.45, 0.70), 3: (0.0, 0.62, 0.45)}
for mode, colour in colours.items():
    pick = vtk.vtkThreshold()
    pick.SetInputData(bonds)
    pick.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_CELLS, "failure_mode")
    pick.SetLowerThreshold(mode - 0.5)
    pick.SetUpperThreshold(mode + 0.5)
    pick.SetThresholdFunction(vtk.vtkThreshold.THRESHOLD_BETWEEN)
    surface = vtk.vtkGeometryFilter()
    surface.SetInputConnection(pick.GetOutputPort())
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetLineWidth(0.6 if mode == 0 else 2.0)
    renderer.AddActor(actor)

tool_mapper = vtk.vtkPolyDataMapper()
tool_mapper.SetInputData(read("tools"))
tool_mapper.ScalarVisibilityOff()
tool_actor = vtk.vtkActor()
tool_actor.SetMapper(tool_mapper)
tool_actor.GetProperty().SetColor(0.22, 0.27, 0.36)
renderer.AddActor(tool_actor)

window = vtk.vtkRenderWindow()
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
x0, x1, y0, y1, _, _ = discs.GetBounds()
width = 1200
window.SetSize(width, int(width * (y1 - y0 + 0.06) / (x1 - x0 + 0.02)))
camera = renderer.GetActiveCamera()
camera.ParallelProjectionOn()
camera.SetFocalPoint((x0 + x1) / 2, (y0 + y1 + 0.04) / 2, 0)
camera.SetPosition((x0 + x1) / 2, (y0 + y1 + 0.04) / 2, 1)
camera.SetParallelScale((y1 - y0 + 0.06) / 2)
window.Render()
grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
writer = vtk.vtkJPEGWriter() if out.endswith(".jpg") else vtk.vtkPNGWriter()
if out.endswith(".jpg"):
    writer.SetQuality(75)  # a paper bin's 20,000 bonds compress poorly as PNG
writer.SetFileName(out)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
