/**
 * @class vtkMRNavImageWriter
 * @brief Writes a vtkImageData as MetaImage (.mha) or NIfTI (.nii, .nii.gz)
 * with its orientation in the header.
 *
 * MetaImage gets Offset and TransformMatrix (as ITK writes them, LPS mm);
 * NIfTI gets qform and sform (RAS mm, as the format defines). VTK 9.2's
 * MetaImage writer cannot store a direction matrix, hence the small header
 * writer here; NIfTI goes through vtkNIFTIImageWriter. The file is written
 * under a temporary name and renamed, so a failure leaves no partial file.
 */
#ifndef vtkMRNavImageWriter_h
#define vtkMRNavImageWriter_h

#include "MRNavWritersModule.h"
#include "vtkWriter.h"

#include <string>

class vtkImageData;

class MRNAVWRITERS_EXPORT vtkMRNavImageWriter : public vtkWriter
{
public:
  static vtkMRNavImageWriter* New();
  vtkTypeMacro(vtkMRNavImageWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

protected:
  vtkMRNavImageWriter();
  ~vtkMRNavImageWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkMRNavImageWriter(const vtkMRNavImageWriter&) = delete;
  void operator=(const vtkMRNavImageWriter&) = delete;

  bool WriteMetaImage(vtkImageData* image, const std::string& path);
  bool WriteNIFTI(vtkImageData* image, const std::string& path);

  std::string FileName;
};

#endif
