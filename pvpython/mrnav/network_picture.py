"""The pictures of a vessel network: ``mrnav network --picture``, each
branch as the tube of its lumen radius, coloured by its share of the inlet's
flow (blue little, red all), labelled with its number and flow; and
``mrnav routes``' routes.png, the network pale and each route drawn through
it in the colour of its rank, labelled with its verdict."""

from .picture_window import picture_window
from .scene import write_png

# Blue (no flow) to red (the inlet's), through a light middle.
LOW, MIDDLE, HIGH = (0.23, 0.30, 0.75), (0.87, 0.87, 0.87), (0.71, 0.02, 0.15)


def share_colour(share):
    share = min(1.0, max(0.0, share))
    a, b, t = (LOW, MIDDLE, share / 0.5) if share < 0.5 else (MIDDLE, HIGH, (share - 0.5) / 0.5)
    return tuple(a[k] + (b[k] - a[k]) * t for k in range(3))


# Route 1, 2, 3, ... (then again): green, orange, purple, teal, brown.
RANK_COLOURS = [(0.10, 0.62, 0.47), (0.85, 0.37, 0.01), (0.46, 0.44, 0.70),
                (0.12, 0.47, 0.71), (0.55, 0.34, 0.16)]


def _tube(network, cell, constant_radius=None):
    """Cell `cell` of `network` as a tube: of its MaximumInscribedSphereRadius,
    or of `constant_radius` (mm) all along."""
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
    if constant_radius is None:
        tube.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    else:
        tube.SetRadius(constant_radius)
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
        tube, middle = _tube(network, cell)
        q = flow.GetValue(cell)
        window.surface("branch %d" % cell, tube,
                       share_colour(abs(q) / inlet_flow if inlet_flow > 0 else 0.0))
        window.words("label %d" % cell, "%d: %.2f ml/s" % (cell, q), None, font_size=14,
                     bold=True, point=middle, offset=(16, 10))
    window.words("title", "vessel network: %d branches, flow per branch (of %g ml/s at the "
                 "inlet; blue little, red all)" % (network.GetNumberOfCells(), inlet_flow),
                 "top", font_size=16, bold=True)
    _look_across(window, network)
    write_png(window.draw(size), path)
    for cell in range(network.GetNumberOfCells()):
        window.hide("label %d" % cell)
    window.hide("title")
    return path


def _look_across(window, network):
    """Looking along the network's thinnest extent, its longest upright."""
    window.show_axes(True)
    bounds = network.GetBounds()
    extents = [bounds[2 * k + 1] - bounds[2 * k] for k in range(3)]
    thinnest, longest = extents.index(min(extents)), extents.index(max(extents))
    if thinnest == longest:
        thinnest = (longest + 1) % 3
    position, up = [0.3, -0.3, 0.3], [0.0, 0.0, 0.0]
    position[thinnest] = 1.0 if thinnest != 1 else -1.0
    up[longest] = 1.0
    position[longest] = 0.0
    window.look(position, up, zoom=0.9)


def render_routes(network, routes, rows, path, size=(1200, 900)):
    """The network pale, and through it each route of `routes` (MRNav Vessel
    Routes' output, RouteRank its final rank) as a tube in its rank's
    colour, the best on top, each labelled with its rank and verdict
    (`rows`: routes.csv's rows, with "search_rank")."""
    window = picture_window()
    window.clear((1.0, 1.0, 1.0))
    for cell in range(network.GetNumberOfCells()):
        tube, _ = _tube(network, cell)
        window.surface("branch %d" % cell, tube, (0.80, 0.80, 0.80), opacity=0.35)
    radius = network.GetPointData().GetArray("MaximumInscribedSphereRadius")
    radii = sorted(radius.GetValue(n) for n in range(radius.GetNumberOfTuples()))
    typical = radii[len(radii) // 2]
    labels = []
    for row in sorted(rows, key=lambda r: -r["rank"]):
        cell = row["search_rank"] - 1
        # Later ranks wider and see-through, so that where routes share a
        # vessel the best shows inside the others.
        tube, middle = _tube(routes, cell,
                             constant_radius=typical * (0.2 + 0.1 * (row["rank"] - 1)))
        colour = RANK_COLOURS[(row["rank"] - 1) % len(RANK_COLOURS)]
        window.surface("route %d" % row["rank"], tube, colour,
                       opacity=1.0 if row["rank"] == 1 else 0.45)
        name = "route label %d" % row["rank"]
        against = row["against_flow_mm"]
        window.words(name, "route %d: %s, %.0f mm%s"
                     % (row["rank"], row["verdict"], row["length_mm"],
                        ", %.0f mm against the flow" % against if against > 0 else ""),
                     None, font_size=15, bold=True, rgb=colour, point=middle,
                     offset=(16, 10 + 18 * (row["rank"] - 1)))
        labels.append(name)
    source = routes.GetFieldData().GetArray("SourceNode").GetTuple3(0)
    target = routes.GetFieldData().GetArray("TargetNode").GetTuple3(0)
    window.words("routes source", "source", None, font_size=15, bold=True, point=source,
                 offset=(12, -14))
    window.words("routes target", "target", None, font_size=15, bold=True, point=target,
                 offset=(12, -14))
    window.words("routes title", "routes from the source to the target, best first (%d planned)"
                 % len(rows), "top", font_size=16, bold=True)
    _look_across(window, network)
    write_png(window.draw(size), path)
    for name in labels + ["routes source", "routes target", "routes title"]:
        window.hide(name)
    return path
