#include "vtkMRNavGradientWaveformWriter.h"

#include "MRNavAtomicFile.h"
#include "MRNavSafetyFields.h"

#include "PulseqSequence.h"
#include "SafetyVerdict.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <vtksys/MD5.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkMRNavGradientWaveformWriter);

namespace {

constexpr double kMilli = 1e3;

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Md5Hex(const std::string& text)
{
  vtksysMD5* md5 = vtksysMD5_New();
  vtksysMD5_Initialize(md5);
  vtksysMD5_Append(
    md5, reinterpret_cast<const unsigned char*>(text.data()), static_cast<int>(text.size()));
  char hex[33];
  vtksysMD5_FinalizeHex(md5, hex);
  vtksysMD5_Delete(md5);
  return std::string(hex, 32);
}

/// The frame of the table's gradient columns, as MRNav Gradient Waveform
/// records it: the scanner's axes, for a patient position (head first
/// supine for a table that does not say, as that filter assumes).
struct GradientFrame
{
  std::string patientPosition = "HFS";
  std::string description = "scanner x, y, z (HFS: L, P, S)";
};

GradientFrame GradientFrameOf(vtkFieldData* field)
{
  GradientFrame frame;
  const auto text = [field](const char* name) {
    auto* array = vtkStringArray::SafeDownCast(field->GetAbstractArray(name));
    return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
  };
  if (!text("PatientPosition").empty()) {
    frame.patientPosition = text("PatientPosition");
    frame.description = text("GradientFrame").empty()
                          ? "scanner x, y, z (" + frame.patientPosition + ")"
                          : text("GradientFrame");
  }
  return frame;
}

template<typename... Values>
std::string Format(const char* pattern, Values... values)
{
  char text[160];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

} // namespace

vtkMRNavGradientWaveformWriter::vtkMRNavGradientWaveformWriter() = default;

int vtkMRNavGradientWaveformWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

void vtkMRNavGradientWaveformWriter::Fail(const std::string& message)
{
  this->LastErrorMessage = message;
  this->SetErrorCode(vtkErrorCode::UnknownError);
  vtkErrorMacro(<< message);
}

void vtkMRNavGradientWaveformWriter::WriteData()
{
  this->LastErrorMessage.clear();
  this->Violations.clear();
  if (this->FileName.empty()) {
    this->Fail("no file name is set");
    return;
  }
  vtkTable* table = vtkTable::SafeDownCast(this->GetInput());
  const char* names[] = { "time_s", "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m" };
  vtkDataArray* columns[4] = {};
  for (int c = 0; c < 4; ++c) {
    columns[c] = table ? vtkDataArray::SafeDownCast(table->GetColumnByName(names[c])) : nullptr;
    if (!columns[c]) {
      this->Fail(std::string("the input has no '") + names[c] +
                 "' column: connect output 0 of MRNav Gradient Waveform");
      return;
    }
  }

  std::string text;
  try {
    const mrnav::WaveformLimits given = mrnav::WaveformLimitsOf(table->GetFieldData());
    const mrnav::ScannerLimits& limits = given.limits;
    mrnav::GradientWaveform commanded;
    for (vtkIdType n = 0; n < table->GetNumberOfRows(); ++n) {
      commanded.time_s.push_back(columns[0]->GetTuple1(n));
      commanded.gradient_T_per_m.emplace_back(columns[1]->GetTuple1(n) / kMilli,
                                              columns[2]->GetTuple1(n) / kMilli,
                                              columns[3]->GetTuple1(n) / kMilli);
    }
    const mrnav::GradientWaveform played = mrnav::withZeroEnds(commanded, limits, given.raster_s);
    const GradientFrame frame = GradientFrameOf(table->GetFieldData());

    // The interlock: the one verdict, on what the coils would play.
    const mrnav::SafetyVerdict verdict =
      mrnav::judgeSafety(played, limits, mrnav::RunOutcomeOf(table->GetFieldData()));
    for (const mrnav::SafetyReason& reason : verdict.reasons) {
      this->Violations.push_back(reason.message);
    }
    if (!verdict.safe && !this->OverrideSafetyInterlock) {
      this->Fail("safety interlock: nothing written to '" + this->FileName +
                 "': the plan is not safe: " + mrnav::joinReasons(verdict) +
                 ". Set OverrideSafetyInterlock to write it anyway.");
      return;
    }

    std::ostringstream out;
    out.precision(12);
    if (EndsWith(this->FileName, ".seq")) {
      mrnav::PulseqOptions options;
      options.gradientRaster_s = given.raster_s;
      options.blockDurationRaster_s = given.raster_s;
      options.createdBy = "MRNav " MRNAV_VERSION;
      // Pulseq's x, y, z are the scanner's gradient axes; which way the
      // patient lay decides what they mean anatomically.
      options.definitions.emplace_back("PatientPosition", frame.patientPosition);
      options.definitions.emplace_back("MRNavGradientFrame", frame.description);
      options.definitions.emplace_back("MRNavGMax_mT_per_m",
                                       Format("%.9g", limits.maxGradient_T_per_m * kMilli));
      options.definitions.emplace_back("MRNavSlewLimit_T_per_m_per_s",
                                       Format("%.9g", limits.maxSlewRate_T_per_m_per_s));
      options.definitions.emplace_back("MRNavRmsFraction", Format("%.9g", limits.maxRmsFraction));
      options.definitions.emplace_back("MRNavRmsWindow_s", Format("%.9g", limits.rmsWindow_s));
      options.definitions.emplace_back(
        "MRNavPnsMode", limits.pnsMode == mrnav::PnsMode::Normal ? "normal" : "first-level");
      options.definitions.emplace_back("MRNavPnsPercent",
                                       Format("%.4g", verdict.hyperbolicPns.percentOfLimitTotal));
      options.definitions.emplace_back(
        "MRNavNerveResponsePnsPercent",
        Format("%.4g", verdict.nerveResponsePns.percentOfLimitTotal));
      options.definitions.emplace_back("MRNavTimeOffset", Format("%.9g", played.time_s.front()));
      if (this->Violations.empty()) {
        options.definitions.emplace_back("MRNavSafetyInterlock", "passed");
      } else {
        options.definitions.emplace_back("MRNavSafetyInterlock", "overridden");
        options.definitions.emplace_back("MRNavSafetyViolations", mrnav::joinReasons(verdict));
      }
      const std::string body = mrnav::formatPulseq(played, options);
      text = body + mrnav::pulseqSignature(Md5Hex(body));
    } else {
      // The frame travels as two constant columns after the amplitudes: the
      // file stays a plain CSV that any reader takes, and a row read alone
      // still says what its axes are.
      out << "time_s,gx_mT_per_m,gy_mT_per_m,gz_mT_per_m,frame,patient_position\n";
      for (std::size_t n = 0; n < played.time_s.size(); ++n) {
        const Eigen::Vector3d g = played.gradient_T_per_m[n] * kMilli;
        out << played.time_s[n] << "," << g.x() << "," << g.y() << "," << g.z() << ",scanner,"
            << frame.patientPosition << "\n";
      }
      text = out.str();
    }
  } catch (const std::exception& error) {
    this->Fail(error.what());
    return;
  }
  if (!mrnav::WriteTextAtomically(this->FileName, text)) {
    this->Fail("cannot write '" + this->FileName + "'");
  }
}

void vtkMRNavGradientWaveformWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "OverrideSafetyInterlock: " << this->OverrideSafetyInterlock << "\n";
}
