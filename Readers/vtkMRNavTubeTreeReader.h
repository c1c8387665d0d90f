/**
 * @class vtkMRNavTubeTreeReader
 * @brief Reads a TubeTK vessel tree (.tre) as centerline polylines.
 *
 * One polyline per tube, in world (patient LPS) mm as TubeTK writes them
 * (mrnav::parseTubeTree), with the tube's radius as point data
 * MaximumInscribedSphereRadius and cell data TubeId and ParentTubeId. A
 * child tube starts on or near its parent: MRNav Vessel Network joins it
 * there. Field data CoordinateSystemIsRAS = 0 (LPS). A file that cannot be
 * read or parsed is an error naming the line, and no output.
 */
#ifndef vtkMRNavTubeTreeReader_h
#define vtkMRNavTubeTreeReader_h

#include "MRNavReadersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVREADERS_EXPORT vtkMRNavTubeTreeReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavTubeTreeReader* New();
  vtkTypeMacro(vtkMRNavTubeTreeReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// 1 when the file opens and starts like a spatial-object file.
  static int CanReadFile(const char* fileName);

  /// Why the last read failed (empty after success).
  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavTubeTreeReader();
  ~vtkMRNavTubeTreeReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavTubeTreeReader(const vtkMRNavTubeTreeReader&) = delete;
  void operator=(const vtkMRNavTubeTreeReader&) = delete;

  std::string FileName;
  std::string LastErrorMessage;
};

#endif
