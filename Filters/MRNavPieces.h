// MRNav's filters are serial: a path, a navigation run and its waveform are
// one piece each. In a parallel pipeline (MPI pvbatch) ParaView asks every
// rank for its piece of each output; rank 0's piece holds all of it and the
// others stay empty. Otherwise every rank's copy would be drawn and charted
// once more (a translucent corridor twice as opaque, a time series that runs
// twice).
#ifndef MRNavPieces_h
#define MRNavPieces_h

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace mrnav {

/// Whether the request is for a piece other than the first (on the port
/// that is asked for; the others may carry no request): the outputs are then
/// left empty.
inline bool IsLaterPiece(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port) {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
        info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0) {
      return true;
    }
  }
  return false;
}

} // namespace mrnav

#endif
