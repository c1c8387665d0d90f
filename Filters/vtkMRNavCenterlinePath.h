/**
 * @class vtkMRNavCenterlinePath
 * @brief One path of a centerline file from another tool, as MRNav plans on it.
 *
 * Input: centerline polylines as VMTK, SimVascular, 3D Slicer or MRNav write
 * them (mrnav::findCenterlinePaths): one polyline; several cells that share
 * their first point (vmtkcenterlines, one cell per source-target path); or a
 * tree of short segments (SimVascular), assembled from the common inlet to
 * each outlet. Point data: the lumen radius (MaximumInscribedSphereRadius);
 * an arc-length array (SimVascular's Path, VMTK's Abscissas), when present,
 * tells a tree's inlet (else the widest end is); EquivalentRadius (MRNav
 * Vessel Centerline's fitted radius, for the flow), when present, is passed
 * on along the path, never below the lumen radius.
 *
 * The coordinates (and the radius) times UnitScale are mm (10 for
 * SimVascular's centimetres); with InputIsRAS the file is in RAS (VMTK, 3D
 * Slicer) and is turned to patient LPS.
 *
 * Output: the chosen path, inlet first, in LPS mm, with the VMTK arrays
 * MaximumInscribedSphereRadius, Abscissas (computed from the points),
 * Curvature, Torsion and the Frenet frame. Curvature, torsion and frame come
 * from a smooth fit of the points over arc length (mrnav::CurvatureFit) of
 * width CurvatureWidth (mm; 0: automatic, 1.5 times the median lumen
 * radius and at least twice the median point spacing), not from the pchip
 * interpolant of the positions. The path is the one whose end is
 * nearest TargetPoint (mm after UnitScale, in the input's frame) when
 * UseTargetPoint is on, else number PathIndex (in the order the outlets
 * appear in the file), else the first. A target farther than
 * TargetTolerance lumen radii from every path end is refused. Field data:
 * CoordinateSystemIsRAS (0: the output is LPS), PathLayout,
 * NumberOfPaths, ChosenPath, PathEnds (LPS mm) and PathLengths (mm) of every
 * path, so that a user can see the others, and CurvatureWidth (mm, the width
 * used). The names of the point data and of PathEnds and PathLengths are
 * properties (<Name>ArrayName) with these defaults; the arc length that
 * tells a tree's inlet is read under the other tools' names.
 */
#ifndef vtkMRNavCenterlinePath_h
#define vtkMRNavCenterlinePath_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavCenterlinePath : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavCenterlinePath* New();
  vtkTypeMacro(vtkMRNavCenterlinePath, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Input coordinates times this are mm (10 for cm, 1000 for m).
  vtkSetMacro(UnitScale, double);
  vtkGetMacro(UnitScale, double);
  /// The input is in RAS (x, y negated against patient LPS).
  vtkSetMacro(InputIsRAS, bool);
  vtkGetMacro(InputIsRAS, bool);
  vtkBooleanMacro(InputIsRAS, bool);
  /// The path to follow by number (-1: the first).
  vtkSetMacro(PathIndex, int);
  vtkGetMacro(PathIndex, int);
  /// Follow the path whose end is nearest TargetPoint instead.
  vtkSetMacro(UseTargetPoint, bool);
  vtkGetMacro(UseTargetPoint, bool);
  vtkBooleanMacro(UseTargetPoint, bool);
  vtkSetVector3Macro(TargetPoint, double);
  vtkGetVector3Macro(TargetPoint, double);
  /// A TargetPoint farther than this many lumen radii (the radius at the
  /// nearest path end) from every path end is refused, naming that end and
  /// its distance: a target in the wrong frame or unit is not quietly
  /// matched to some end. 0 turns the check off.
  vtkSetMacro(TargetTolerance, double);
  vtkGetMacro(TargetTolerance, double);
  /// Points closer than this (mm, after UnitScale) are one: segments join.
  vtkSetMacro(MergeTolerance, double);
  vtkGetMacro(MergeTolerance, double);

  /// Width of the fit that gives Curvature, Torsion and the frame, mm
  /// (0: automatic, mrnav::defaultCurvatureWidth_m). Negative refused.
  vtkSetMacro(CurvatureWidth, double);
  vtkGetMacro(CurvatureWidth, double);

  /// The lumen radius, read and written under this name.
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  /// The area-equivalent radius, passed on under this name when the input
  /// has it.
  vtkSetStdStringFromCharMacro(EquivalentRadiusArrayName);
  vtkGetCharFromStdStringMacro(EquivalentRadiusArrayName);
  /// The output's point data.
  vtkSetStdStringFromCharMacro(AbscissaArrayName);
  vtkGetCharFromStdStringMacro(AbscissaArrayName);
  vtkSetStdStringFromCharMacro(CurvatureArrayName);
  vtkGetCharFromStdStringMacro(CurvatureArrayName);
  vtkSetStdStringFromCharMacro(TorsionArrayName);
  vtkGetCharFromStdStringMacro(TorsionArrayName);
  vtkSetStdStringFromCharMacro(FrenetTangentArrayName);
  vtkGetCharFromStdStringMacro(FrenetTangentArrayName);
  vtkSetStdStringFromCharMacro(FrenetNormalArrayName);
  vtkGetCharFromStdStringMacro(FrenetNormalArrayName);
  vtkSetStdStringFromCharMacro(FrenetBinormalArrayName);
  vtkGetCharFromStdStringMacro(FrenetBinormalArrayName);
  /// The output's field data, one tuple per path of the input.
  vtkSetStdStringFromCharMacro(PathEndsArrayName);
  vtkGetCharFromStdStringMacro(PathEndsArrayName);
  vtkSetStdStringFromCharMacro(PathLengthsArrayName);
  vtkGetCharFromStdStringMacro(PathLengthsArrayName);

  /// Why the last run failed (empty after success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavCenterlinePath() = default;
  ~vtkMRNavCenterlinePath() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavCenterlinePath(const vtkMRNavCenterlinePath&) = delete;
  void operator=(const vtkMRNavCenterlinePath&) = delete;

  double UnitScale = 1.0;
  bool InputIsRAS = false;
  int PathIndex = -1;
  bool UseTargetPoint = false;
  double TargetPoint[3] = { 0.0, 0.0, 0.0 };
  double TargetTolerance = 3.0;
  double MergeTolerance = 1e-3;
  double CurvatureWidth = 0.0;
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string EquivalentRadiusArrayName = "EquivalentRadius";
  std::string AbscissaArrayName = "Abscissas";
  std::string CurvatureArrayName = "Curvature";
  std::string TorsionArrayName = "Torsion";
  std::string FrenetTangentArrayName = "FrenetTangent";
  std::string FrenetNormalArrayName = "FrenetNormal";
  std::string FrenetBinormalArrayName = "FrenetBinormal";
  std::string PathEndsArrayName = "PathEnds";
  std::string PathLengthsArrayName = "PathLengths";
  std::string LastErrorMessage;
};

#endif
