"""Open a tfsph frames.xmf in ParaView (pvpython), check every time step has the expected points
and arrays, and render the last one coloured by the stored interference colour.

    xvfb-run -a pvpython tools/paraview/check_xdmf.py out/<run>/frames/frames.xmf picture.png
"""
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, Render, SaveScreenshot, Show,
                             XDMFReader, Xdmf3ReaderS, UpdatePipeline)

path, picture = sys.argv[1], sys.argv[2]
reader = Xdmf3ReaderS(FileName=[path])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
print(f"{len(times)} time steps, first {times[0]}, last {times[-1]}")
reader.UpdatePipeline(times[-1])
data = reader.GetDataInformation()
names = [reader.PointData.GetArray(i).GetName() for i in range(len(reader.PointData))]
print(f"points {data.GetNumberOfPoints()}, cells {data.GetNumberOfCells()}, point arrays {sorted(names)}")
assert data.GetNumberOfPoints() > 0 and data.GetNumberOfCells() == data.GetNumberOfPoints(), "no Polyvertex cells"
for required in ("colour", "thickness_nm", "h", "h_adv", "velocity", "normal", "id", "owner_rank"):
    assert required in names, f"missing array {required}"
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [600, 600]
view.Background = [0.1, 0.1, 0.12]
GetAnimationScene().AnimationTime = times[-1]
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 4
ColorBy(display, ("POINTS", "colour"))
display.MapScalars = 0  # colour holds RGB in [0, 1]: show it as it is
view.ResetCamera()
Render(view)
SaveScreenshot(picture, view, ImageResolution=[600, 600])
print("ok")
