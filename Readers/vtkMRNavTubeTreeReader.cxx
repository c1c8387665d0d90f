#include "vtkMRNavTubeTreeReader.h"

#include "TubeTree.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkMRNavTubeTreeReader);

vtkMRNavTubeTreeReader::vtkMRNavTubeTreeReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMRNavTubeTreeReader::CanReadFile(const char* fileName)
{
  std::ifstream file(fileName ? fileName : "");
  for (std::string line; std::getline(file, line);) {
    if (line.find("ObjectType") != std::string::npos)
      return 1;
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      return 0;
  }
  return 0;
}

int vtkMRNavTubeTreeReader::RequestData(vtkInformation*,
                                        vtkInformationVector**,
                                        vtkInformationVector* outputVector)
{
  this->LastErrorMessage.clear();
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  std::ifstream file(this->FileName);
  std::vector<mrnav::TubeTreeTube> tubes;
  try {
    if (!file)
      throw std::invalid_argument("cannot be opened");
    std::ostringstream text;
    text << file.rdbuf();
    tubes = mrnav::parseTubeTree(text.str());
  } catch (const std::exception& error) {
    this->LastErrorMessage = "'" + this->FileName + "': " + error.what();
    vtkErrorMacro(<< this->LastErrorMessage);
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MaximumInscribedSphereRadius");
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> tubeId, parentId;
  tubeId->SetName("TubeId");
  parentId->SetName("ParentTubeId");
  for (const mrnav::TubeTreeTube& tube : tubes) {
    lines->InsertNextCell(static_cast<vtkIdType>(tube.points.size()));
    for (std::size_t k = 0; k < tube.points.size(); ++k) {
      lines->InsertCellPoint(points->InsertNextPoint(tube.points[k].data()));
      radius->InsertNextValue(tube.radii[k]);
    }
    tubeId->InsertNextValue(tube.id);
    parentId->InsertNextValue(tube.parentId);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->SetActiveScalars("MaximumInscribedSphereRadius");
  output->GetCellData()->AddArray(tubeId);
  output->GetCellData()->AddArray(parentId);
  vtkNew<vtkIntArray> frame;
  frame->SetName("CoordinateSystemIsRAS");
  frame->InsertNextValue(0);
  output->GetFieldData()->AddArray(frame);
  return 1;
}

void vtkMRNavTubeTreeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
