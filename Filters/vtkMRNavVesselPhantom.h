/**
 * @class vtkMRNavVesselPhantom
 * @brief Synthetic MR angiogram of known geometry, with its exact centerline.
 *
 * Output 0 is a vtkImageData (bright lumen on darker tissue, partial volume at
 * the wall, Rician noise, optional smooth bias, anisotropic voxels and an
 * arbitrary direction matrix and origin). Output 1 is the exact centerline as
 * a vtkPolyData of polylines in patient LPS millimetres, one line per outlet,
 * with the lumen radius (mm) and the abscissa (mm) as point data.
 *
 * All lengths are in millimetres; the core works in metres.
 */
#ifndef vtkMRNavVesselPhantom_h
#define vtkMRNavVesselPhantom_h

#include "MRNavFiltersModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkWrappingHints.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavVesselPhantom : public vtkImageAlgorithm
{
public:
  static vtkMRNavVesselPhantom* New();
  vtkTypeMacro(vtkMRNavVesselPhantom, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The enumerations' values, names and labels, a line
  /// "Property<TAB>value<TAB>name<TAB>label" per entry (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

  enum ShapeType
  {
    STRAIGHT = 0,
    HELIX = 1,
    S_CURVE = 2,
    BIFURCATION = 3,
    ANEURYSM = 4
  };

  vtkSetClampMacro(Shape, int, STRAIGHT, ANEURYSM);
  vtkGetMacro(Shape, int);

  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  /// Voxel size, mm.
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  /// Patient LPS position of voxel (0, 0, 0), mm.
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  /// Row-major 3x3 matrix whose columns are the patient directions of the index axes.
  void SetDirection(double e00,
                    double e01,
                    double e02,
                    double e10,
                    double e11,
                    double e12,
                    double e20,
                    double e21,
                    double e22);
  void SetDirection(const double elements[9]);
  const double* GetDirection() const VTK_SIZEHINT(9) { return this->Direction; }

  /// Lumen radius at the injection end and at the far end (S-curve), mm.
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetMacro(EndRadius, double);
  vtkGetMacro(EndRadius, double);
  /// Helix radius (also the S-curve's lateral swing) and pitch per turn, mm.
  vtkSetMacro(HelixRadius, double);
  vtkGetMacro(HelixRadius, double);
  vtkSetMacro(HelixPitch, double);
  vtkGetMacro(HelixPitch, double);
  /// Angle between each daughter branch and the trunk, degrees.
  vtkSetMacro(BranchAngle, double);
  vtkGetMacro(BranchAngle, double);

  vtkSetMacro(LumenIntensity, double);
  vtkGetMacro(LumenIntensity, double);
  vtkSetMacro(TissueIntensity, double);
  vtkGetMacro(TissueIntensity, double);
  /// Standard deviation of each Gaussian channel of the Rician noise.
  vtkSetMacro(NoiseSigma, double);
  vtkGetMacro(NoiseSigma, double);
  /// Peak relative amplitude of the smooth multiplicative bias field, in [0, 1).
  vtkSetMacro(BiasAmplitude, double);
  vtkGetMacro(BiasAmplitude, double);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  /// Spacing of the exact centerline samples, mm.
  vtkSetMacro(CenterlineSpacing, double);
  vtkGetMacro(CenterlineSpacing, double);

  /// Names of the image scalars and the centerline arrays.
  vtkSetStdStringFromCharMacro(ScalarArrayName);
  vtkGetCharFromStdStringMacro(ScalarArrayName);
  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  vtkSetStdStringFromCharMacro(AbscissaArrayName);
  vtkGetCharFromStdStringMacro(AbscissaArrayName);

protected:
  vtkMRNavVesselPhantom();
  ~vtkMRNavVesselPhantom() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavVesselPhantom(const vtkMRNavVesselPhantom&) = delete;
  void operator=(const vtkMRNavVesselPhantom&) = delete;

  // Set by the constructor from the core's VesselPhantomParameters.
  int Shape;
  int Dimensions[3];
  double Spacing[3];
  double Origin[3];
  double Direction[9];
  double Radius;
  double EndRadius;
  double HelixRadius;
  double HelixPitch;
  double BranchAngle;
  double LumenIntensity;
  double TissueIntensity;
  double NoiseSigma;
  double BiasAmplitude;
  int Seed;
  double CenterlineSpacing;
  std::string ScalarArrayName = "MRAngiogram";
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string AbscissaArrayName = "Abscissas";
  std::string EnumerationTable;
};

#endif
