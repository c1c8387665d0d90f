/**
 * @class vtkMRNavCorridorTube
 * @brief The virtual fixture: the corridor the sphere's centre must stay in.
 *
 * Input: a centerline (polylines, patient mm) with the lumen radius as point
 * data (MaximumInscribedSphereRadius by default, as VMTK and
 * vtkMRNavVesselCenterline write it). Corridor radius = lumen radius −
 * sphere radius − safety margin (never below zero).
 *
 * Output 0: the corridor surface, a capped tube of that varying radius
 * (white in the paper's figures). Output 1: the centerline with point data
 * CorridorRadius, Clearance (lumen radius − sphere radius) and Navigable
 * (0/1). Output 2: a table of the abscissa ranges where the corridor closes
 * (the sphere plus margin does not fit), with the worst shortfall.
 * All lengths in mm. The point data's names are properties
 * (<Name>ArrayName) with these defaults; the table's columns (Path,
 * FromAbscissa, ToAbscissa, WorstShortfall) keep fixed names.
 */
#ifndef vtkMRNavCorridorTube_h
#define vtkMRNavCorridorTube_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavCorridorTube : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavCorridorTube* New();
  vtkTypeMacro(vtkMRNavCorridorTube, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Radius of the ferromagnetic sphere, mm.
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  /// Distance kept from the wall on top of the sphere's radius, mm.
  vtkSetMacro(SafetyMargin, double);
  vtkGetMacro(SafetyMargin, double);
  /// Sides of the drawn tube.
  vtkSetClampMacro(NumberOfSides, int, 3, 256);
  vtkGetMacro(NumberOfSides, int);

  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  vtkSetStdStringFromCharMacro(AbscissaArrayName);
  vtkGetCharFromStdStringMacro(AbscissaArrayName);
  /// The point data of output 1 (CorridorRadius also of output 0).
  vtkSetStdStringFromCharMacro(CorridorRadiusArrayName);
  vtkGetCharFromStdStringMacro(CorridorRadiusArrayName);
  vtkSetStdStringFromCharMacro(ClearanceArrayName);
  vtkGetCharFromStdStringMacro(ClearanceArrayName);
  vtkSetStdStringFromCharMacro(NavigableArrayName);
  vtkGetCharFromStdStringMacro(NavigableArrayName);

  /// Why the last run failed (empty after success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavCorridorTube();
  ~vtkMRNavCorridorTube() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavCorridorTube(const vtkMRNavCorridorTube&) = delete;
  void operator=(const vtkMRNavCorridorTube&) = delete;

  // Set by the constructor from the core's CorridorParameters.
  double SphereRadius;
  double SafetyMargin;
  int NumberOfSides = 24;
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string AbscissaArrayName = "Abscissas";
  std::string CorridorRadiusArrayName = "CorridorRadius";
  std::string ClearanceArrayName = "Clearance";
  std::string NavigableArrayName = "Navigable";
  std::string LastErrorMessage;
};

#endif
