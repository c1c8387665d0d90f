"""The tubes the 3D pictures draw a path as: made from the path's points
alone, outside the pipeline, with as few of them as the tube's look needs."""

# Of a tube's radius: how near the line through its neighbours a path's point
# may be and be left out of its tube (thinned).
THIN = 1e-3


def lines_of(data):
    """The points, the point normals (the tube follows them when there are
    some) and the lines of `data`. None of its arrays: a tube copies each
    onto every one of its points, which was most of its work (4 times the
    bare tube) for a solid colour that uses none of them."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    bare = vtkPolyData()
    bare.SetPoints(data.GetPoints())
    normals = data.GetPointData().GetNormals()
    if normals is not None:
        bare.GetPointData().SetNormals(normals)
    bare.SetLines(data.GetLines())
    return bare


def tube_of(lines, radius):
    """ParaView's Tube of `lines` (capped), 16 sides."""
    from vtkmodules.vtkFiltersCore import vtkTubeFilter

    tube = vtkTubeFilter()
    tube.SetInputData(lines)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(16)
    tube.SetCapping(1)
    tube.Update()
    return tube.GetOutput()


def without_normals(tube):
    """`tube` without its normals: flat shaded, each facet in one shade."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    flat = vtkPolyData()
    flat.SetPoints(tube.GetPoints())
    flat.SetStrips(tube.GetStrips())
    flat.SetPolys(tube.GetPolys())
    return flat


def thinned(lines, radius):
    """`lines` (lines_of) without the points their tube of `radius` does
    not need: those within THIN x `radius` of the line through the points
    kept on either side (each line's ends stay). The simulator records its
    path about every millisecond: the demo's 9 s run has 8700 points, whose
    tube of 280 000 triangles took llvmpipe longer than the rest of a tile.
    Of the 150 points left the tube differs by a thousandth of its radius,
    far below a pixel."""
    from vtkmodules.vtkFiltersCore import vtkDecimatePolylineFilter

    decimate = vtkDecimatePolylineFilter()
    decimate.SetInputData(lines)
    decimate.SetTargetReduction(1.0)  # as far as the error allows
    decimate.SetMaximumError(THIN * radius)
    decimate.Update()
    return decimate.GetOutput()


def travelled_counts(whole, picks):
    """Per time of `picks`, how many points the simulator's output 0 holds at
    that time (the path travelled so far: the points of its one line up to
    the last with Time at most t, at least one), from its whole run; None
    when `whole` is not such a path. Without numpy, whose import (0.12 s)
    would be the pictures' alone."""
    import bisect

    times = whole.GetPointData().GetArray("Time")
    if times is None or whole.GetNumberOfLines() != 1:
        return None
    ids = whole.GetLines().GetConnectivityArray()
    along = [times.GetValue(ids.GetValue(n)) for n in range(ids.GetNumberOfValues())]
    if not along or any(later < earlier for earlier, later in zip(along, along[1:])):
        return None
    return [max(1, bisect.bisect_right(along, t + 1e-9)) for t in picks]


def thinned_steps(whole, travelled, radius):
    """Per count of `travelled`, the line of the first that many points of
    the one line of `whole` (lines_of), thinned (thinned); None for one
    point. The line is cut where each step ends before it is thinned, so
    that each step's line ends where its sphere is."""
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    ids = whole.GetLines().GetConnectivityArray()
    if ids.GetNumberOfValues() < 2:
        return [None] * len(travelled)
    ends = sorted({count - 1 for count in travelled if count > 1} | {ids.GetNumberOfValues() - 1})
    offsets, pieces = ids.NewInstance(), ids.NewInstance()
    offsets.InsertNextValue(0)
    start = 0
    for end in ends:
        pieces.InsertTuples(pieces.GetNumberOfTuples(), end - start + 1, start, ids)
        offsets.InsertNextValue(pieces.GetNumberOfTuples())
        start = end
    cut = vtkPolyData()
    cut.SetPoints(whole.GetPoints())
    cut.GetPointData().SetNormals(whole.GetPointData().GetNormals())
    cells = vtkCellArray()
    cells.SetData(offsets, pieces)
    cut.SetLines(cells)
    kept = thinned(cut, radius)
    # Each piece begins with the point the one before ends with.
    along, upto = [], {}
    piece = vtkIdList()
    for n, end in enumerate(ends):
        kept.GetLines().GetCellAtId(n, piece)
        along += [piece.GetId(k) for k in range(0 if n == 0 else 1, piece.GetNumberOfIds())]
        upto[end + 1] = len(along)
    steps = []
    for count in travelled:
        if count < 2:
            steps.append(None)
            continue
        line = vtkCellArray()
        line.InsertNextCell(upto[count])
        for point in along[:upto[count]]:
            line.InsertCellPoint(point)
        step = vtkPolyData()
        step.SetPoints(kept.GetPoints())
        step.GetPointData().SetNormals(kept.GetPointData().GetNormals())
        step.SetLines(line)
        steps.append(step)
    return steps


def line_length(lines):
    """Points of the longest line of `lines`."""
    cells = lines.GetLines()
    return max((cells.GetCellSize(c) for c in range(cells.GetNumberOfCells())), default=0)


def last_point(lines):
    """The last point of the last line (the simulator's: where the sphere is)."""
    from vtkmodules.vtkCommonCore import vtkIdList

    cells = lines.GetLines()
    ids = vtkIdList()
    cells.GetCellAtId(cells.GetNumberOfCells() - 1, ids)
    return lines.GetPoint(ids.GetId(ids.GetNumberOfIds() - 1))
