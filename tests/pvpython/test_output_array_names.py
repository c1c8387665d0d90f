"""Every output array name is a property: a chain of the filters with each
name set to one of its own (phantom -> centerline -> path -> corridor)
writes the arrays under those names, and the default names appear nowhere.
The next filter finds its input arrays under the names given to it."""

import sys

import mrnav
from paraview import servermanager

simple = mrnav.load_plugin()
mrnav.plugin.quiet_vtk_errors()
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def fetch(proxy, port=0):
    proxy.UpdatePipeline()
    proxy.UpdatePropertyInformation()
    error = proxy.GetProperty("LastErrorMessage")
    if error is not None and error.GetData():
        failures.append("%s failed: %s" % (proxy.GetXMLLabel(), error.GetData()))
    return servermanager.Fetch(proxy, idx=port)


def names(attributes):
    return {attributes.GetAbstractArray(i).GetName()
            for i in range(attributes.GetNumberOfArrays())}


def expect(where, attributes, renamed):
    """`attributes` holds each renamed array and none under its default."""
    present = names(attributes)
    for default, name in renamed.items():
        check(name in present, "%s: no '%s' array (has %s)" % (where, name, sorted(present)))
        check(default not in present,
              "%s: the default name '%s' is still written" % (where, default))


def renamed(*defaults):
    return {default: "My" + default for default in defaults}


# The phantom's image and exact centerline.
phantom = simple.MRNavVesselPhantom(Shape=1, ScalarArrayName="MyMRAngiogram",
                                    RadiusArrayName="MyMaximumInscribedSphereRadius",
                                    AbscissaArrayName="MyAbscissas")
image = fetch(phantom, 0)
expect("MRNav Vessel Phantom, image", image.GetPointData(), renamed("MRAngiogram"))
exact = fetch(phantom, 1)
expect("MRNav Vessel Phantom, centerline", exact.GetPointData(),
       renamed("MaximumInscribedSphereRadius", "Abscissas"))
source = exact.GetPoint(0)
target = exact.GetPoint(exact.GetNumberOfPoints() - 1)

# The centerline from the image: point data, per-path field data, the label.
point_arrays = renamed("MaximumInscribedSphereRadius", "EquivalentRadius", "Abscissas",
                       "Curvature", "Torsion", "FrenetTangent", "FrenetNormal",
                       "FrenetBinormal")
path_arrays = renamed("Length", "Tortuosity", "MinimumRadius", "MaximumRadius")
centerline = simple.MRNavVesselCenterline(
    Input=phantom, SourcePoint=source, TargetPoint=target,
    RadiusArrayName="MyMaximumInscribedSphereRadius",
    EquivalentRadiusArrayName="MyEquivalentRadius", AbscissaArrayName="MyAbscissas",
    CurvatureArrayName="MyCurvature", TorsionArrayName="MyTorsion",
    FrenetTangentArrayName="MyFrenetTangent", FrenetNormalArrayName="MyFrenetNormal",
    FrenetBinormalArrayName="MyFrenetBinormal", LengthArrayName="MyLength",
    TortuosityArrayName="MyTortuosity", MinimumRadiusArrayName="MyMinimumRadius",
    MaximumRadiusArrayName="MyMaximumRadius", LabelArrayName="MyVesselLabel")
found = fetch(centerline, 0)
check(found.GetNumberOfPoints() > 10, "MRNav Vessel Centerline: %d points"
      % found.GetNumberOfPoints())
expect("MRNav Vessel Centerline, point data", found.GetPointData(), point_arrays)
expect("MRNav Vessel Centerline, field data", found.GetFieldData(), path_arrays)
scalars = found.GetPointData().GetScalars()
check(scalars is not None and scalars.GetName() == "MyMaximumInscribedSphereRadius",
      "MRNav Vessel Centerline: the active scalars are %s, not the radius"
      % (scalars.GetName() if scalars else None))
length = found.GetFieldData().GetArray("MyLength")
check(length is not None and length.GetNumberOfTuples() == 1 and length.GetValue(0) > 20.0,
      "MRNav Vessel Centerline: MyLength holds %s" % (
          [length.GetValue(i) for i in range(length.GetNumberOfTuples())] if length else None))
label = fetch(centerline, 2).GetPointData().GetScalars()
check(label is not None and label.GetName() == "MyVesselLabel",
      "MRNav Vessel Centerline, label: scalars named %s" % (label.GetName() if label else None))

# One path of it, read under the names given and written under others.
path = simple.MRNavCenterlinePath(
    Input=centerline, RadiusArrayName="MyMaximumInscribedSphereRadius",
    EquivalentRadiusArrayName="MyEquivalentRadius", AbscissaArrayName="PathAbscissas",
    CurvatureArrayName="PathCurvature", TorsionArrayName="PathTorsion",
    FrenetTangentArrayName="PathTangent", FrenetNormalArrayName="PathNormal",
    FrenetBinormalArrayName="PathBinormal", PathEndsArrayName="MyPathEnds",
    PathLengthsArrayName="MyPathLengths")
chosen = fetch(path)
present = names(chosen.GetPointData())
for name in ("MyMaximumInscribedSphereRadius", "MyEquivalentRadius", "PathAbscissas",
             "PathCurvature", "PathTorsion", "PathTangent", "PathNormal", "PathBinormal"):
    check(name in present, "MRNav Centerline Path: no '%s' array (has %s)"
          % (name, sorted(present)))
for default in ("Abscissas", "Curvature", "Torsion", "FrenetTangent", "FrenetNormal",
                "FrenetBinormal", "EquivalentRadius"):
    check(default not in present, "MRNav Centerline Path: the default name '%s' is still "
          "written" % default)
expect("MRNav Centerline Path, field data", chosen.GetFieldData(),
       renamed("PathEnds", "PathLengths"))

# The corridor around it.
corridor = simple.MRNavCorridorTube(
    Input=path, RadiusArrayName="MyMaximumInscribedSphereRadius",
    AbscissaArrayName="PathAbscissas", CorridorRadiusArrayName="MyCorridorRadius",
    ClearanceArrayName="MyClearance", NavigableArrayName="MyNavigable")
annotated = fetch(corridor, 1)
expect("MRNav Corridor Tube, centerline", annotated.GetPointData(),
       renamed("CorridorRadius", "Clearance", "Navigable"))
tube = fetch(corridor, 0)
tube_scalars = tube.GetPointData().GetScalars()
check(tube_scalars is not None and tube_scalars.GetName() == "MyCorridorRadius",
      "MRNav Corridor Tube, surface: active scalars %s"
      % (tube_scalars.GetName() if tube_scalars else None))

print("output array names: %d failures" % len(failures), file=sys.__stdout__)
if failures:
    for failure in failures:
        print("FAIL: " + failure, file=sys.__stderr__)
    sys.exit(1)
