/**
 * @class vtkMRNavGradientWaveform
 * @brief The gradient waveform the scanner would play for a simulated run,
 * with its safety assessment and cues.
 *
 * Input: the time series of vtkMRNavTrajectorySimulator (output 1: columns
 * time_s, abscissa_mm, gx/gy/gz_mT_per_m in patient LPS, saturated,
 * inside_corridor; field data PatientPosition, e.g. "HFS"). The commands are
 * first turned into the scanner's gradient axes (mrnav::scannerFromPatient):
 * everything after — the waveform, the limits, the nerve-response model's
 * axis weights, the cues and the output — is in the scanner frame. A table
 * without PatientPosition is taken as head first supine (scanner x, y, z =
 * L, P, S); an unknown position is an error that names it. Each command is
 * ramped at the slew limit from what the coils carry, then held;
 * breakpoints lie on the gradient raster (10 µs by default).
 *
 * Output 0: the waveform as breakpoints of a piecewise-linear G(t) (time_s,
 * gx/gy/gz_mT_per_m, scanner axes) with, per segment starting there, the
 * slew per axis (T/m/s) and dB/dt per axis at the evaluation radius (T/s);
 * field data: the input's (passed through), Feasible, VerdictReasons,
 * MaxAbsGradient, MaxSlewRate, MaxDbdt (per axis), MaxRmsGradient (per
 * axis, mT/m), MaxRmsGradientNorm (of |G|, mT/m), RmsWindow (the window
 * used, s: the run's length when shorter than RmsWindow) and RmsWholeRun,
 * PnsPercent (IEC hyperbolic law, per axis and total),
 * NerveResponsePnsPercent (total), the limits (Limit.*), PatientPosition and
 * GradientFrame (e.g. "scanner x, y, z (HFS: L, P, S)").
 * Output 1: the cues (severity, kind, from_mm, to_mm, message), e.g. where
 * the controller asks for more than G_max, where the RMS over the window is
 * above its limit, where the sphere leaves the corridor, and the PNS margin.
 */
#ifndef vtkMRNavGradientWaveform_h
#define vtkMRNavGradientWaveform_h

#include "MRNavFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class MRNAVFILTERS_EXPORT vtkMRNavGradientWaveform : public vtkTableAlgorithm
{
public:
  static vtkMRNavGradientWaveform* New();
  vtkTypeMacro(vtkMRNavGradientWaveform, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The enumerations' values, names and labels, a line
  /// "Property<TAB>value<TAB>name<TAB>label" per entry (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

  /// G_max per axis (mT/m) and slew limit (T/m/s).
  vtkSetMacro(MaximumGradient, double);
  vtkGetMacro(MaximumGradient, double);
  vtkSetMacro(MaximumSlewRate, double);
  vtkGetMacro(MaximumSlewRate, double);
  /// 0: normal operating mode (80 % of the PNS threshold); 1: first level (100 %).
  vtkSetClampMacro(PnsMode, int, 0, 1);
  vtkGetMacro(PnsMode, int);
  /// Distance from isocentre at which dB/dt is evaluated, m.
  vtkSetMacro(EvaluationRadius, double);
  vtkGetMacro(EvaluationRadius, double);
  /// Gradient raster time, s.
  vtkSetMacro(RasterTime, double);
  vtkGetMacro(RasterTime, double);
  /// Fraction of G_max kept for control: commands above it are warned of.
  vtkSetMacro(ControlMargin, double);
  vtkGetMacro(ControlMargin, double);
  /// Coil heating: the RMS gradient over any window of RmsWindow (s) may be
  /// at most MaximumRmsFraction · G_max, per axis.
  vtkSetMacro(MaximumRmsFraction, double);
  vtkGetMacro(MaximumRmsFraction, double);
  vtkSetMacro(RmsWindow, double);
  vtkGetMacro(RmsWindow, double);

  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRNavGradientWaveform();
  ~vtkMRNavGradientWaveform() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavGradientWaveform(const vtkMRNavGradientWaveform&) = delete;
  void operator=(const vtkMRNavGradientWaveform&) = delete;

  // Set by the constructor from the core (ScannerLimits, the raster and the
  // control margin of WaveformCues.h), in this filter's units.
  double MaximumGradient;
  double MaximumSlewRate;
  int PnsMode;
  double EvaluationRadius;
  double RasterTime;
  double ControlMargin;
  double MaximumRmsFraction;
  double RmsWindow;
  std::string LastErrorMessage;
  std::string EnumerationTable;
};

#endif
