/**
 * @class vtkMRNavImageReader
 * @brief Reads MetaImage (.mha/.mhd) and NIfTI (.nii/.nii.gz) volumes and
 * DICOM series (a folder, or one DICOM file) with their orientation, in
 * patient LPS millimetres.
 *
 * ParaView 5.11's stock readers drop the orientation: the MetaImage reader
 * ignores TransformMatrix, no NIfTI reader is registered, and the DICOM reader
 * ignores ImageOrientationPatient. This reader lets VTK's readers decode the
 * voxels, then attaches the origin and direction matrix of the file
 * (MetaImage Offset/TransformMatrix as ITK writes them; NIfTI sform, else
 * qform, converted from RAS to LPS), so that
 * TransformContinuousIndexToPhysicalPoint gives patient coordinates.
 *
 * When FileName is a folder, its DICOM files are read as one series: slices
 * are stacked in the order of their ImagePositionPatient along the slice
 * normal (never by file name or InstanceNumber), the slice spacing is the
 * median distance between neighbours (a warning when they are not evenly
 * spaced), and files that are not DICOM images are skipped. Voxel (i, j, k)
 * is DICOM pixel (column i, row j) of the k-th slice, as ITK reads DICOM:
 * origin = ImagePositionPatient of the first slice, direction columns = the
 * row direction, the column direction and their cross product (the first and
 * second triples of ImageOrientationPatient and the normal), spacing =
 * (PixelSpacing[1], PixelSpacing[0], slice spacing). A single DICOM file is a
 * series of one slice, SliceThickness (else 1 mm) thick. Slices of differing
 * size, orientation or pixel spacing are an error, as is a folder with no
 * DICOM image. Only uncompressed transfer syntaxes can be decoded (VTK's
 * DICOM parser); RescaleSlope/Intercept are applied as VTK's reader applies
 * them.
 */
#ifndef vtkMRNavImageReader_h
#define vtkMRNavImageReader_h

#include "MRNavReadersModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkImageReader2;

class MRNAVREADERS_EXPORT vtkMRNavImageReader : public vtkImageAlgorithm
{
public:
  static vtkMRNavImageReader* New();
  vtkTypeMacro(vtkMRNavImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// 1 when the name has an extension this reader understands, names a
  /// DICOM file, or names a folder that holds at least one DICOM file.
  static int CanReadFile(const char* fileName);

  /// Origin (mm) and row-major direction matrix found in the file, valid
  /// after UpdateInformation().
  const double* GetFileOrigin() const { return this->FileOrigin; }
  const double* GetFileDirection() const { return this->FileDirection; }

  /// The DICOM files of the series in stacking order (file k is slice k),
  /// valid after UpdateInformation(); none unless a DICOM series was read.
  int GetNumberOfSliceFiles() const { return static_cast<int>(this->SliceFileNames.size()); }
  const char* GetSliceFileName(int k) const;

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
  bool ReadDICOMSeriesInformation(bool isFolder, vtkInformation* outInfo);
  int ReadDICOMSeriesData(vtkImageData* output);

  std::string FileName;
  vtkSmartPointer<vtkImageReader2> Delegate;
  double FileOrigin[3] = { 0, 0, 0 };
  double FileDirection[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

  // The DICOM series found by RequestInformation, for RequestData.
  std::vector<std::string> SliceFileNames;
  int SliceDimensions[2] = { 0, 0 };
  double SeriesSpacing[3] = { 1, 1, 1 };
  int SeriesScalarType = 0;
  int SeriesComponents = 1;
};

#endif
