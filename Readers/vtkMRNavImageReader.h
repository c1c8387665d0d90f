/**
 * @class vtkMRNavImageReader
 * @brief Reads MetaImage (.mha/.mhd) and NIfTI (.nii/.nii.gz) volumes with
 * their orientation, in patient LPS millimetres.
 *
 * ParaView 5.11's stock readers drop the orientation: the MetaImage reader
 * ignores TransformMatrix and no NIfTI reader is registered. This reader lets
 * VTK's readers decode the voxels, then attaches the origin and direction
 * matrix of the file (MetaImage Offset/TransformMatrix as ITK writes them;
 * NIfTI sform, else qform, converted from RAS to LPS), so that
 * TransformContinuousIndexToPhysicalPoint gives patient coordinates.
 */
#ifndef vtkMRNavImageReader_h
#define vtkMRNavImageReader_h

#include "MRNavReadersModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkImageReader2;

class MRNAVREADERS_EXPORT vtkMRNavImageReader : public vtkImageAlgorithm
{
public:
  static vtkMRNavImageReader* New();
  vtkTypeMacro(vtkMRNavImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// 1 when the name has an extension this reader understands.
  static int CanReadFile(const char* fileName);

  /// Origin (mm) and row-major direction matrix found in the file, valid
  /// after UpdateInformation().
  const double* GetFileOrigin() const { return this->FileOrigin; }
  const double* GetFileDirection() const { return this->FileDirection; }

protected:
  vtkMRNavImageReader();
  ~vtkMRNavImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavImageReader(const vtkMRNavImageReader&) = delete;
  void operator=(const vtkMRNavImageReader&) = delete;

  bool ReadMetaImageGeometry(const std::string& fileName);
  bool ReadNIFTIGeometry();

  std::string FileName;
  vtkSmartPointer<vtkImageReader2> Delegate;
  double FileOrigin[3] = { 0, 0, 0 };
  double FileDirection[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
};

#endif
