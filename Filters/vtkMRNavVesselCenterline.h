/**
 * @class vtkMRNavVesselCenterline
 * @brief Centerline of the vessels between an injection site and targets,
 * from an MR angiogram or a lumen surface.
 *
 * Input: a vtkImageData of any scalar type with a bright lumen (its origin,
 * spacing and direction matrix are honoured), or a lumen surface
 * (vtkPolyData), closed or clipped open at its inlet and outlets as VMTK,
 * VaMPy and SimVascular keep them, which is voxelised first. Open ends (the
 * surface's boundary loops) are capped after an extension of about a radius
 * along their normals, so the distance to the wall, and the radius, at an
 * opening is the vessel's and not the cap's. A seed near an opening (within
 * Seed Tolerance or the opening's radius of its cap, or in its extension)
 * is moved to the opening's centre.
 *
 * Steps: multi-scale Frangi vesselness (Hessian eigenvalues with Eigen, in
 * parallel with vtkSMPTools); an intensity threshold, automatic (Otsu on the
 * vesselness-weighted histogram) or given; the connected lumen component
 * that holds the injection site (a flood fill in the core: this ParaView lacks
 * vtkImageConnectivityFilter); a cost low deep
 * in the lumen from VTK's Euclidean distance transform; the minimal path
 * (Dijkstra, 26-neighbourhood) to each target; sub-voxel centering by circle
 * fits to the wall in planes normal to the path; pchip resampling; the
 * radius at each resampled point is the distance to the nearest wall in 3D
 * (mrnav::ComputeInscribedRadii): the lumen isosurface at the threshold for
 * an image, the input surface itself for a surface. Curvature,
 * torsion and the Frenet frame come from a smooth fit of the centred points
 * over arc length (mrnav::CurvatureFit) of width CurvatureWidth (mm; 0:
 * automatic, 1.5 times the path's median radius and at least twice its
 * median point spacing), not from the pchip interpolant.
 *
 * Output 0: one polyline per target in patient LPS mm (RAS on request), with
 * point data MaximumInscribedSphereRadius (mm: the inscribed sphere's, the
 * clearance the corridor is built from), EquivalentRadius (mm: the circle
 * fitted to the wall in the normal plane, for flow and area), Abscissas
 * (mm), Curvature (1/mm), Torsion (1/mm), FrenetTangent, FrenetNormal,
 * FrenetBinormal, and
 * field data Length, Tortuosity, MinimumRadius, MaximumRadius,
 * CurvatureWidth (the fit's width; one value per path, mm),
 * Threshold, PointsOutsideLumen (centre points the radius is 0 at),
 * NumberOfOpenEnds and SeedsAtOpenEnds (surface input: openings
 * found, seeds moved to one) and the stage timings (ms). Output 1: the lumen
 * surface. Output 2: the label image VesselLabel (1 in the lumen component
 * of the seeds); both leave out the extensions in front of the openings.
 * The names of the point data, of Length, Tortuosity, MinimumRadius and
 * MaximumRadius and of the label are properties (<Name>ArrayName, the label
 * LabelArrayName) with these defaults; the run's report (CurvatureWidth and
 * the other settings used, the counts, the timings) keeps fixed names.
 *
 * Each stage reports its progress and names itself in the progress text
 * (ParaView's progress bar, the command line's progress lines).
 */
#ifndef vtkMRNavVesselCenterline_h
#define vtkMRNavVesselCenterline_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkWrappingHints.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

class MRNAVFILTERS_EXPORT vtkMRNavVesselCenterline : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavVesselCenterline* New();
  vtkTypeMacro(vtkMRNavVesselCenterline, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Injection site, patient LPS mm (the frame of the view's point handles).
  vtkSetVector3Macro(SourcePoint, double);
  vtkGetVector3Macro(SourcePoint, double);
  /// Targets, patient LPS mm; one path is made for each.
  void SetNumberOfTargetPoints(int count);
  void SetTargetPoint(int index, double x, double y, double z);
  void AddTargetPoint(double x, double y, double z);
  void RemoveAllTargetPoints();
  /// The first target (the one the GUI's point widget moves).
  void SetTargetPoint(double x, double y, double z) { this->SetTargetPoint(0, x, y, z); }
  /// The first target; (0, 0, 0) while there is none.
  const double* GetTargetPoint() VTK_SIZEHINT(3);
  /// Targets after the first (GUI list); RemoveAllAdditionalTargetPoints keeps the first.
  void AddAdditionalTargetPoint(double x, double y, double z);
  void RemoveAllAdditionalTargetPoints();
  int GetNumberOfTargetPoints() const { return static_cast<int>(this->TargetPoints.size() / 3); }

  /// Outputs in RAS instead of LPS, for 3D Slicer and VMTK; the seeds stay
  /// in patient LPS.
  vtkSetMacro(UseRAS, bool);
  vtkGetMacro(UseRAS, bool);

  /// 0: automatic threshold (Otsu on the vesselness-weighted histogram); 1: Threshold.
  vtkSetMacro(UseManualThreshold, bool);
  vtkGetMacro(UseManualThreshold, bool);
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  /// Vesselness scales (Gaussian sigma, mm) from MinimumScale to MaximumScale.
  vtkSetMacro(UseVesselness, bool);
  vtkGetMacro(UseVesselness, bool);
  vtkSetMacro(MinimumScale, double);
  vtkGetMacro(MinimumScale, double);
  vtkSetMacro(MaximumScale, double);
  vtkGetMacro(MaximumScale, double);
  vtkSetClampMacro(NumberOfScales, int, 1, 10);
  vtkGetMacro(NumberOfScales, int);
  /// Work only in the box around the seeds' vessel, found at a cheap first
  /// threshold (mrnav::RegionAroundSeeds), not over the whole image.
  vtkSetMacro(RestrictToVessel, bool);
  vtkGetMacro(RestrictToVessel, bool);
  /// Trace a path to every end of the source's lumen instead of to the
  /// target points: the whole vascular bed reachable from it, for MRNav
  /// Vessel Network. The stages run over the whole image.
  vtkSetMacro(FindEnds, bool);
  vtkGetMacro(FindEnds, bool);
  /// With FindEnds: a branch must leave the vessel it starts from by this
  /// many lumen radii to count (shorter: a bump of the wall).
  vtkSetMacro(EndSpurFactor, double);
  vtkGetMacro(EndSpurFactor, double);

  /// A seed may lie at most this far (mm) outside the lumen; it is moved to
  /// the nearest lumen voxel.
  vtkSetMacro(SeedTolerance, double);
  vtkGetMacro(SeedTolerance, double);
  /// Gaussian smoothing of the centred path along its length (sigma, mm; 0:
  /// none), against voxel-scale jitter in the curvature.
  vtkSetMacro(SmoothingLength, double);
  vtkGetMacro(SmoothingLength, double);
  /// The points' smoothing grows to this fraction of the local lumen radius
  /// (0: SmoothingLength everywhere): the centre of a wide vessel is defined
  /// only to a fraction of its radius. Radii are reduced by how far their
  /// points move, so the corridor never widens.
  vtkSetClampMacro(SmoothingRadiusFraction, double, 0.0, 4.0);
  vtkGetMacro(SmoothingRadiusFraction, double);
  /// Distance between output points along the path, mm.
  vtkSetMacro(ResampleSpacing, double);
  vtkGetMacro(ResampleSpacing, double);
  /// Width of the fit that gives Curvature, Torsion and the frame, mm
  /// (0: automatic per path, mrnav::defaultCurvatureWidth_m). Negative refused.
  vtkSetMacro(CurvatureWidth, double);
  vtkGetMacro(CurvatureWidth, double);

  /// Surface input: coordinates times UnitScale are mm (10 for cm);
  /// voxel size of the voxelisation, mm (0: automatic, the smallest lumen
  /// radius at the seeds over mrnav::kSurfaceVoxelsPerRadius).
  vtkSetMacro(UnitScale, double);
  vtkGetMacro(UnitScale, double);
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);

  vtkSetMacro(GenerateSurface, bool);
  vtkGetMacro(GenerateSurface, bool);

  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  vtkSetStdStringFromCharMacro(EquivalentRadiusArrayName);
  vtkGetCharFromStdStringMacro(EquivalentRadiusArrayName);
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
  /// Field data of output 0, one value per path: its length (mm) and
  /// tortuosity along the points written, and its smallest and largest
  /// inscribed radius (mm).
  vtkSetStdStringFromCharMacro(LengthArrayName);
  vtkGetCharFromStdStringMacro(LengthArrayName);
  vtkSetStdStringFromCharMacro(TortuosityArrayName);
  vtkGetCharFromStdStringMacro(TortuosityArrayName);
  vtkSetStdStringFromCharMacro(MinimumRadiusArrayName);
  vtkGetCharFromStdStringMacro(MinimumRadiusArrayName);
  vtkSetStdStringFromCharMacro(MaximumRadiusArrayName);
  vtkGetCharFromStdStringMacro(MaximumRadiusArrayName);
  /// The label image's scalars (output 2).
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);

  /// The last error message (empty after a successful run): what a CLI prints.
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavVesselCenterline();
  ~vtkMRNavVesselCenterline() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavVesselCenterline(const vtkMRNavVesselCenterline&) = delete;
  void operator=(const vtkMRNavVesselCenterline&) = delete;

  double SourcePoint[3] = { 0, 0, 0 };
  std::vector<double> TargetPoints;
  double FirstTargetPoint[3] = { 0.0, 0.0, 0.0 }; ///< GetTargetPoint's answer
  bool UseRAS = false;
  bool UseManualThreshold = false;
  double Threshold = 0.0;
  // Set by the constructor from the core (CenterlineOptions, CenterlineSeed).
  bool UseVesselness;
  double MinimumScale;
  double MaximumScale;
  int NumberOfScales;
  bool RestrictToVessel;
  bool FindEnds;
  double EndSpurFactor;
  double SeedTolerance;
  double SmoothingLength;
  double SmoothingRadiusFraction;
  // Settings of this filter alone.
  double ResampleSpacing = 0.5;
  double CurvatureWidth = 0.0;
  double UnitScale = 1.0;
  double VoxelSize = 0.0;
  bool GenerateSurface = true;
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string EquivalentRadiusArrayName = "EquivalentRadius";
  std::string AbscissaArrayName = "Abscissas";
  std::string CurvatureArrayName = "Curvature";
  std::string TorsionArrayName = "Torsion";
  std::string FrenetTangentArrayName = "FrenetTangent";
  std::string FrenetNormalArrayName = "FrenetNormal";
  std::string FrenetBinormalArrayName = "FrenetBinormal";
  std::string LengthArrayName = "Length";
  std::string TortuosityArrayName = "Tortuosity";
  std::string MinimumRadiusArrayName = "MinimumRadius";
  std::string MaximumRadiusArrayName = "MaximumRadius";
  std::string LabelArrayName = "VesselLabel";
  std::string LastErrorMessage;
};

#endif
