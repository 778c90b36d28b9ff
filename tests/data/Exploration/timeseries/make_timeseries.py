# Writes the small time series used by the Exploration tests (run with Debian's python3-vtk9):
# a 5x4 plane at three times, point array "height" = (1 + t) * sin(x + t) and a cell array
# "pressure" = 10 * t + cell id, listed out of order in wave.pvd (the reader sorts by time).
import math
import vtk

times = [0.0, 0.5, 1.5]
for i, t in enumerate(times):
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(0, 0, 0)
    plane.SetPoint1(4, 0, 0)
    plane.SetPoint2(0, 3, 0)
    plane.SetResolution(4, 3)
    plane.Update()
    poly = plane.GetOutput()
    poly.GetPointData().Initialize()
    height = vtk.vtkDoubleArray()
    height.SetName("height")
    for p in range(poly.GetNumberOfPoints()):
        x = poly.GetPoint(p)[0]
        height.InsertNextValue((1.0 + t) * math.sin(x + t))
    poly.GetPointData().AddArray(height)
    pressure = vtk.vtkDoubleArray()
    pressure.SetName("pressure")
    for c in range(poly.GetNumberOfCells()):
        pressure.InsertNextValue(10.0 * t + c)
    poly.GetCellData().AddArray(pressure)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName("wave_%03d.vtp" % i)
    w.SetInputData(poly)
    w.SetDataModeToAscii()
    w.Write()

with open("wave.pvd", "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
    for i in (2, 0, 1):
        f.write('    <DataSet timestep="%g" part="0" file="wave_%03d.vtp"/>\n' % (times[i], i))
    f.write('  </Collection>\n</VTKFile>\n')
