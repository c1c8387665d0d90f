/**
 * @class vtkMRNavLumenSurface
 * @brief Lumen isosurface of an MR angiogram in patient coordinates.
 *
 * ParaView's Contour filter places the surface as if the image had no
 * direction matrix; vtkFlyingEdges3D honours it, so this filter wraps that
 * one. The isovalue is either given or, by default, half-way between the
 * scalar range's ends (the wall of a bright lumen on dark tissue).
 */
#ifndef vtkMRNavLumenSurface_h
#define vtkMRNavLumenSurface_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class MRNAVFILTERS_EXPORT vtkMRNavLumenSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavLumenSurface* New();
  vtkTypeMacro(vtkMRNavLumenSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Use Isovalue instead of the automatic mid-range level.
  vtkSetMacro(UseIsovalue, bool);
  vtkGetMacro(UseIsovalue, bool);
  vtkSetMacro(Isovalue, double);
  vtkGetMacro(Isovalue, double);
  /// Isovalue of the last run (the automatic one unless UseIsovalue).
  vtkGetMacro(IsovalueUsed, double);

protected:
  vtkMRNavLumenSurface() = default;
  ~vtkMRNavLumenSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavLumenSurface(const vtkMRNavLumenSurface&) = delete;
  void operator=(const vtkMRNavLumenSurface&) = delete;

  bool UseIsovalue = false;
  double Isovalue = 0.0;
  double IsovalueUsed = 0.0;
};

#endif
