"""Renders a run's damage map at its last snapshot, warped by the displacement, to a PNG, through
the XDMF3 reader, and fails if the picture is blank or the warp is not the displacement.
Usage: pvbatch render.py RUN.xmf OUT.png"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, Render, ResetCamera,
                             SaveScreenshot, Show, WarpByVector, Xdmf3ReaderS)
from vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

xmf, png = os.path.abspath(sys.argv[1]), sys.argv[2]
reader = Xdmf3ReaderS(FileName=[xmf])
t = reader.TimestepValues[-1]
scale = 100.0  # displacements are ~0.1 mm on a 0.1 m plate: magnified to be seen
warp = WarpByVector(Input=reader, Vectors=["POINTS", "displacement"], ScaleFactor=scale)
warp.UpdatePipeline(t)
before, after = servermanager.Fetch(reader), servermanager.Fetch(warp)
u = vtk_to_numpy(before.GetPointData().GetArray("displacement"))
points = vtk_to_numpy(before.GetPoints().GetData())
warped = vtk_to_numpy(after.GetPoints().GetData())
if not np.allclose(warped, points + scale * u, rtol=0, atol=1e-12 * np.abs(points).max()) or not np.abs(u).max() > 0:
    sys.exit(f"FAIL: the warp is not {scale} x displacement")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 560]
view.ViewTime = t
view.OrientationAxesVisibility = 0
shown = Show(warp, view)
ColorBy(shown, ("POINTS", "damage"))
damage = GetColorTransferFunction("damage")
damage.ApplyPreset("Inferno (matplotlib)", True)
damage.RescaleTransferFunction(0.0, 1.0)
shown.SetScalarBarVisibility(view, True)
view.InteractionMode = "2D"
ResetCamera(view)
Render(view)
SaveScreenshot(png, view, ImageResolution=[1200, 560])
image = vtkPNGReader()
image.SetFileName(png)
image.Update()
pixels = vtk_to_numpy(image.GetOutput().GetPointData().GetScalars())
colours = len(np.unique(pixels.reshape(len(pixels), -1), axis=0))
print(f"  rendered {png}: damage at t={t:.3e} s warped by {scale:g} x displacement, {colours} colours")
if colours < 16:
    sys.exit(f"FAIL: {png} is nearly blank ({colours} colours)")
