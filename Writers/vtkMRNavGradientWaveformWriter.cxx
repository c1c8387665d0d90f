#include "vtkMRNavGradientWaveformWriter.h"

#include "MRNavAtomicFile.h"

#include "PulseqSequence.h"
#include "ScannerSafety.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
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

  mrnav::ScannerLimits limits;
  limits.maxGradient_T_per_m = this->MaximumGradient / kMilli;
  limits.maxSlewRate_T_per_m_per_s = this->MaximumSlewRate;
  limits.pnsMode = this->PnsMode == 0 ? mrnav::PnsMode::Normal : mrnav::PnsMode::FirstLevel;
  limits.dbdtEvaluationRadius_m = this->EvaluationRadius;
  limits.pnsRheobase_T_per_s = this->PnsRheobase;
  limits.pnsChronaxie_s = this->PnsChronaxie;

  std::string text;
  try {
    if (!(this->MaximumGradient > 0.0) || !(this->MaximumSlewRate > 0.0) ||
        !(this->EvaluationRadius > 0.0) || !(this->RasterTime > 0.0)) {
      throw std::invalid_argument(
        "G_max, the slew limit, the evaluation radius and the raster must be positive");
    }
    mrnav::GradientWaveform given;
    for (vtkIdType n = 0; n < table->GetNumberOfRows(); ++n) {
      given.time_s.push_back(columns[0]->GetTuple1(n));
      given.gradient_T_per_m.emplace_back(columns[1]->GetTuple1(n) / kMilli,
                                          columns[2]->GetTuple1(n) / kMilli,
                                          columns[3]->GetTuple1(n) / kMilli);
    }
    const mrnav::GradientWaveform played = mrnav::withZeroEnds(given, limits, this->RasterTime);

    // The interlock. A hair of tolerance: ramps made at exactly the slew
    // limit must pass.
    const mrnav::GradientLimitsReport hardware = mrnav::checkGradientLimits(played, limits);
    const mrnav::PnsReport pns = mrnav::hyperbolicPnsReport(played, limits);
    const char axes[] = { 'x', 'y', 'z' };
    for (int a = 0; a < 3; ++a) {
      const double g = hardware.maxAbsGradient_T_per_m[a] * kMilli;
      if (g > this->MaximumGradient * (1 + 1e-9)) {
        this->Violations.push_back(Format("|G| reaches %.2f mT/m on ", g) + axes[a] +
                                   Format(", above G_max %.2f mT/m", this->MaximumGradient));
      }
      const double slew = hardware.maxAbsSlewRate_T_per_m_per_s[a];
      if (slew > this->MaximumSlewRate * (1 + 1e-6)) {
        this->Violations.push_back(Format("slew reaches %.1f T/m/s on ", slew) + axes[a] +
                                   Format(", above the limit %.1f T/m/s", this->MaximumSlewRate));
      }
    }
    if (pns.percentOfLimitTotal > 100.0 * (1 + 1e-9)) {
      this->Violations.push_back(Format("PNS reaches %.0f %% of the limit at t = %.3f s",
                                        pns.percentOfLimitTotal,
                                        pns.worstTime_s) +
                                 (this->PnsMode == 0 ? " (normal mode, IEC hyperbolic law)"
                                                     : " (first-level mode, IEC hyperbolic law)"));
    }
    if (!this->Violations.empty() && !this->OverrideSafetyInterlock) {
      std::string message = "safety interlock: nothing written to '" + this->FileName + "':";
      for (const std::string& v : this->Violations) {
        message += " " + v + ";";
      }
      message.back() = '.';
      message += " Set OverrideSafetyInterlock to write it anyway.";
      this->Fail(message);
      return;
    }

    std::ostringstream out;
    out.precision(12);
    if (EndsWith(this->FileName, ".seq")) {
      mrnav::PulseqOptions options;
      options.gradientRaster_s = this->RasterTime;
      options.blockDurationRaster_s = this->RasterTime;
      options.createdBy = "MRNav " MRNAV_VERSION;
      options.definitions.emplace_back("MRNavGMax_mT_per_m", Format("%.9g", this->MaximumGradient));
      options.definitions.emplace_back("MRNavSlewLimit_T_per_m_per_s",
                                       Format("%.9g", this->MaximumSlewRate));
      options.definitions.emplace_back("MRNavPnsMode",
                                       this->PnsMode == 0 ? "normal" : "first-level");
      options.definitions.emplace_back("MRNavPnsPercent", Format("%.4g", pns.percentOfLimitTotal));
      options.definitions.emplace_back("MRNavTimeOffset", Format("%.9g", played.time_s.front()));
      if (this->Violations.empty()) {
        options.definitions.emplace_back("MRNavSafetyInterlock", "passed");
      } else {
        options.definitions.emplace_back("MRNavSafetyInterlock", "overridden");
        std::string listed;
        for (const std::string& v : this->Violations) {
          listed += (listed.empty() ? "" : "; ") + v;
        }
        options.definitions.emplace_back("MRNavSafetyViolations", listed);
      }
      const std::string body = mrnav::formatPulseq(played, options);
      text = body + mrnav::pulseqSignature(Md5Hex(body));
    } else {
      out << "time_s,gx_mT_per_m,gy_mT_per_m,gz_mT_per_m\n";
      for (std::size_t n = 0; n < played.time_s.size(); ++n) {
        const Eigen::Vector3d g = played.gradient_T_per_m[n] * kMilli;
        out << played.time_s[n] << "," << g.x() << "," << g.y() << "," << g.z() << "\n";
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
  os << indent << "MaximumGradient (mT/m): " << this->MaximumGradient << "\n";
  os << indent << "MaximumSlewRate (T/m/s): " << this->MaximumSlewRate << "\n";
  os << indent << "OverrideSafetyInterlock: " << this->OverrideSafetyInterlock << "\n";
}
