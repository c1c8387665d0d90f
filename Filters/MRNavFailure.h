// How MRNav filters fail: the message is kept for GetLastErrorMessage (the
// LastErrorMessage information property that scripts read) and reported
// once through VTK's error mechanism; RequestData then returns 0.
#ifndef MRNavFailure_h
#define MRNavFailure_h

#include "vtkObject.h"
#include "vtkSetGet.h"

#include <string>

namespace mrnav {

inline int ReportFailure(vtkObject* self, std::string& lastErrorMessage, const std::string& message)
{
  lastErrorMessage = message;
  vtkErrorWithObjectMacro(self, << message);
  return 0;
}

} // namespace mrnav

#endif
