"""The picture of a vessel network (``mrnav network --picture``): each
branch as the tube of its lumen radius, coloured by its share of the inlet's
flow (blue little, red all), labelled with its number and flow."""

from .picture_window import picture_window
from .scene import write_png

# Blue (no flow) to red (the inlet's), through a light middle.
LOW, MIDDLE, HIGH = (0.23, 0.30, 0.75), (0.87, 0.87, 0.87), (0.71, 0.02, 0.15)


def share_colour(share):
    share = min(1.0, max(0.0, share))
    a, b, t = (LOW, MIDDLE, share / 0.5) if share < 0.5 else (MIDDLE, HIGH, (share - 0.5) / 0.5)
    return tuple(a[k] + (b[k] - a[k]) * t for k in range(3))


def _branch_tube(network, cell):
    """Branch `cell` of `network` as a tube of its MaximumInscribedSphereRadius."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkTubeFilter

    ids = network.GetCell(cell).GetPointIds()
    radius = network.GetPointData().GetArray("MaximumInscribedSphereRadius")
    points, radii, line = vtkPoints(), vtkDoubleArray(), vtkCellArray()
    line.InsertNextCell(ids.GetNumberOfIds())
    for k in range(ids.GetNumberOfIds()):
        p = [0.0, 0.0, 0.0]
        network.GetPoint(ids.GetId(k), p)
        line.InsertCellPoint(points.InsertNextPoint(p))
        radii.InsertNextValue(radius.GetValue(ids.GetId(k)))
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(line)
    data.GetPointData().SetScalars(radii)
    tube = vtkTubeFilter()
    tube.SetInputData(data)
    tube.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tube.SetNumberOfSides(24)
    tube.CappingOn()
    tube.Update()
    middle = [0.0, 0.0, 0.0]
    network.GetPoint(ids.GetId(ids.GetNumberOfIds() // 2), middle)
    return tube.GetOutput(), middle


def render_network(network, path, inlet_flow, size=(1200, 900)):
    """`network` (MRNav Vessel Network's output) as the PNG `path`."""
    window = picture_window()
    window.clear((1.0, 1.0, 1.0))
    flow = network.GetCellData().GetArray("FlowRate")
    for cell in range(network.GetNumberOfCells()):
        tube, middle = _branch_tube(network, cell)
        q = flow.GetValue(cell)
        window.surface("branch %d" % cell, tube,
                       share_colour(abs(q) / inlet_flow if inlet_flow > 0 else 0.0))
        window.words("label %d" % cell, "%d: %.2f ml/s" % (cell, q), None, font_size=14,
                     bold=True, point=middle, offset=(16, 10))
    window.words("title", "vessel network: %d branches, flow per branch (of %g ml/s at the "
                 "inlet; blue little, red all)" % (network.GetNumberOfCells(), inlet_flow),
                 "top", font_size=16, bold=True)
    window.show_axes(True)
    # Looking along the network's thinnest extent, its longest upright.
    bounds = network.GetBounds()
    extents = [bounds[2 * k + 1] - bounds[2 * k] for k in range(3)]
    thinnest, longest = extents.index(min(extents)), extents.index(max(extents))
    position, up = [0.3, -0.3, 0.3], [0.0, 0.0, 0.0]
    position[thinnest] = 1.0 if thinnest != 1 else -1.0
    up[longest] = 1.0
    position[longest] = 0.0
    window.look(position, up, zoom=0.9)
    write_png(window.draw(size), path)
    for cell in range(network.GetNumberOfCells()):
        window.hide("label %d" % cell)
    window.hide("title")
    return path
