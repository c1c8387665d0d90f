// Writes the DICOM series of DICOMTestSeries.h into a folder, for the tests
// that run the command line on a DICOM series without ../shared/data:
//
//   mrnav_test_dicom_series FOLDER [--skip K]...
//
// FOLDER is created; the slices listed with --skip (position indices,
// 0-based) are left out. Prints one line: the file names in position order.
#include "DICOMTestSeries.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " FOLDER [--skip K]...\n";
    return 2;
  }
  const std::string folder = argv[1];
  std::vector<int> skip;
  for (int n = 2; n < argc; ++n) {
    const std::string option = argv[n];
    if (option == "--skip" && n + 1 < argc) {
      skip.push_back(std::atoi(argv[++n]));
    } else {
      std::cerr << argv[0] << ": unknown argument '" << option << "'\n";
      return 2;
    }
  }
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    std::cerr << argv[0] << ": cannot create '" << folder << "': " << error.message() << "\n";
    return 2;
  }
  const dicomtest::Geometry geometry;
  dicomtest::WriteSeries(folder, geometry, skip);
  for (int k = 0; k < geometry.Slices; ++k) {
    std::cout << (k ? " " : "") << dicomtest::FileName(geometry, k);
  }
  std::cout << "\n";
  return 0;
}
