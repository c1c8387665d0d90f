// A folder of DICOM slices (or one DICOM file) as one oriented volume, for
// vtkMRNavImageReader: finding the slices, checking that they form one
// evenly spaced stack, and decoding their pixels with VTK's DICOM parser.
// Failures are returned as one-line messages that name the file and the
// numbers; nothing here reports through VTK, the reader does.
#ifndef MRNavDICOMSeries_h
#define MRNavDICOMSeries_h

#include <functional>
#include <string>
#include <vector>

class vtkImageData;

namespace mrnav {

// DICOM Part 10 magic ("DICM" after the preamble, or at the very start).
bool HasDICOMMagic(const std::string& fileName);

// The regular files of a folder with the DICOM magic, sorted by name;
// `problem` says why the folder could not be listed.
std::vector<std::string> DICOMFilesIn(const std::string& folder, std::string& problem);

// The geometry and pixel layout of a series, in stacking order.
struct DICOMSeries
{
  std::vector<std::string> SliceFileNames;
  int SliceDimensions[2] = { 0, 0 }; // columns, rows
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // row-major, columns = index axes
  int ScalarType = 0;
  int Components = 1;
};

// Reads the headers of the series in `name` (a folder when isFolder, else
// one DICOM file) into `series`. Returns "" when they form one volume, else
// the reason: no DICOM image, slices of another size, orientation, pixel
// spacing or sample count, two slices at one position, a file cut short, a
// slice missing from the stack (a gap over 1.5 times the median spacing),
// or unevenly spaced slices (a gap more than 10 % off the median). Smaller
// irregularities, and missing tags, go to `warnings`.
std::string ScanDICOMSeries(const std::string& name,
                            bool isFolder,
                            DICOMSeries& series,
                            std::vector<std::string>& warnings);

// Decodes the slices of a scanned series into `output` (extent, scalars,
// spacing, origin, direction). Returns "" or the reason it failed, and
// leaves `output` empty then. `progress` gets the fraction read.
std::string ReadDICOMSeriesVoxels(const DICOMSeries& series,
                                  vtkImageData* output,
                                  const std::function<void(double)>& progress);

} // namespace mrnav

#endif
