/**
 * @class vtkMRNavImageReader
 * @brief Reads MetaImage (.mha/.mhd), NIfTI (.nii/.nii.gz) and VTK image
 * (.vti/.vtk) volumes and DICOM series (a folder, or one DICOM file) with
 * their orientation, in patient LPS millimetres, and refuses corrupt files.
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
 * median distance between neighbours (a warning when they differ by more
 * than 1 %), and files that are not DICOM images are skipped. Voxel (i, j, k)
 * is DICOM pixel (column i, row j) of the k-th slice, as ITK reads DICOM:
 * origin = ImagePositionPatient of the first slice, direction columns = the
 * row direction, the column direction and their cross product (the first and
 * second triples of ImageOrientationPatient and the normal), spacing =
 * (PixelSpacing[1], PixelSpacing[0], slice spacing). A single DICOM file is a
 * series of one slice, SliceThickness (else 1 mm) thick. Slices of differing
 * size, orientation or pixel spacing are an error, as is a folder with no
 * DICOM image, a slice file cut short, a missing slice (a gap along the
 * normal over 1.5 times the median spacing) or unevenly spaced slices (a gap
 * more than 10 % off the median). Only uncompressed transfer syntaxes can be
 * decoded (VTK's DICOM parser); RescaleSlope/Intercept are applied as VTK's
 * reader applies them. The series code is in MRNavDICOMSeries. A NIfTI
 * file's scl_slope and scl_inter are applied likewise (a slope of 0, or 1
 * with intercept 0, means none): the voxels are then float, slope * stored +
 * intercept, the values other viewers show, and the field data record
 * RescaleSlope and RescaleIntercept.
 *
 * VTK image files (.vti, and legacy .vtk structured points) are read with
 * VTK's readers and keep the origin and direction they hold.
 *
 * Corrupt files are refused before VTK's readers see them, since those trust
 * the header: a MetaImage or NIfTI header is checked (Filters/Core
 * ImageFileChecks) and the file must hold the voxel bytes it announces;
 * compressed data (MetaImage CompressedData, .nii.gz) must inflate to them.
 * After reading, every format must have delivered one tuple per voxel. A
 * refused file gives no output (an empty image), one error, and
 * LastErrorMessage says why, naming the file and the numbers.
 */
#ifndef vtkMRNavImageReader_h
#define vtkMRNavImageReader_h

#include "MRNavReadersModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkImageData;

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
  /// Corrupt files are found only by reading them.
  static int CanReadFile(const char* fileName);

  /// Origin (mm) and row-major direction matrix found in the file, valid
  /// after UpdateInformation().
  const double* GetFileOrigin() const { return this->FileOrigin; }
  const double* GetFileDirection() const { return this->FileDirection; }

  /// The DICOM files of the series in stacking order (file k is slice k),
  /// valid after UpdateInformation(); none unless a DICOM series was read.
  int GetNumberOfSliceFiles() const { return static_cast<int>(this->SliceFileNames.size()); }
  const char* GetSliceFileName(int k) const;

  /// Why the last read failed, naming the file and the numbers; empty after
  /// a successful one (the LastErrorMessage information property).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavImageReader();
  ~vtkMRNavImageReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavImageReader(const vtkMRNavImageReader&) = delete;
  void operator=(const vtkMRNavImageReader&) = delete;

  // Records the message for LastErrorMessage, reports it once, empties the
  // output; returns 0 for the pipeline.
  int Fail(const std::string& message, vtkInformationVector* outputVector);
  bool ReadMetaImageGeometry(const std::string& fileName);
  void ReadNIFTIGeometry();
  // NIfTI's scl_slope / scl_inter applied to the voxels, recorded in the
  // field data (RescaleSlope, RescaleIntercept).
  void ApplyRescale(vtkImageData* output) const;
  // Runs the delegate's pass, collecting its errors (and with
  // watchOutputWindow the warnings and errors VTK reports without an object);
  // "" or what went wrong.
  std::string RunDelegate(bool informationOnly, bool watchOutputWindow = false);
  int ReadVTKImageInformation(vtkInformation* outInfo, vtkInformationVector* outputVector);

  std::string FileName;
  std::string LastErrorMessage;
  // RequestInformation accepted the file, so RequestData may read it.
  bool Prepared = false;
  vtkSmartPointer<vtkAlgorithm> Delegate;
  // .vti/.vtk files are read whole at information time, to check them.
  vtkSmartPointer<vtkImageData> VTKImage;
  double FileOrigin[3] = { 0, 0, 0 };
  double FileDirection[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  // A NIfTI file's scl_slope / scl_inter (slope 0: none): the voxels are
  // delivered as float slope * stored + intercept, the file's own units.
  double RescaleSlope = 0.0;
  double RescaleIntercept = 0.0;

  // The DICOM series found by RequestInformation, for RequestData.
  std::vector<std::string> SliceFileNames;
  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
