#include "PlantMismatch.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace mrnav {

double& PlantMismatch::operator[](MismatchTerm term)
{
  switch (term) {
    case MismatchTerm::Magnetisation:
      return magnetisation;
    case MismatchTerm::Drag:
      return drag;
    case MismatchTerm::SphereRadius:
      return sphereRadius;
    case MismatchTerm::FlowAmplitude:
      return flowAmplitude;
    case MismatchTerm::FlowPhase:
      return flowPhase_s;
    case MismatchTerm::Gradient:
      return gradient;
  }
  throw std::invalid_argument("invalid MismatchTerm value");
}

double PlantMismatch::operator[](MismatchTerm term) const
{
  return const_cast<PlantMismatch&>(*this)[term];
}

bool PlantMismatch::isNone() const
{
  for (const auto& entry : kMismatchTermNames) {
    if ((*this)[entry.value] != 0.0)
      return false;
  }
  return true;
}

void PlantMismatch::validate() const
{
  for (const auto& entry : kMismatchTermNames) {
    const double value = (*this)[entry.value];
    const bool relative = entry.value != MismatchTerm::FlowPhase;
    if (!std::isfinite(value) || (relative && !(value > -1.0))) {
      throw std::invalid_argument(
        std::string("mismatch ") + entry.name + " = " + std::to_string(value) +
        (relative ? ": a relative change must be above -100 %" : ": the phase must be finite"));
    }
  }
}

std::string PlantMismatch::termsText(bool signedValues, bool skipZero) const
{
  std::string out;
  char buffer[64];
  for (const auto& entry : kMismatchTermNames) {
    const double value = (*this)[entry.value];
    if (skipZero && value == 0.0)
      continue;
    if (entry.value == MismatchTerm::FlowPhase)
      std::snprintf(buffer, sizeof buffer, "%s=%g", entry.name, value);
    else
      std::snprintf(
        buffer, sizeof buffer, signedValues ? "%s=%+g%%" : "%s=%g%%", entry.name, value * 100.0);
    out += (out.empty() ? "" : ",") + std::string(buffer);
  }
  return out;
}

std::string PlantMismatch::text() const
{
  const std::string terms = termsText(true, true);
  return terms.empty() ? "none" : terms;
}

PlantMismatch parsePlantMismatch(const std::string& text,
                                 const char* option,
                                 std::vector<MismatchTerm>* given)
{
  PlantMismatch mismatch;
  if (text.empty() || text == "none")
    return mismatch;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string piece =
      text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t equals = piece.find('=');
    if (equals == std::string::npos) {
      throw std::invalid_argument(std::string(option) + ": '" + piece +
                                  "' is not NAME=VALUE (e.g. magnetisation=-3%)");
    }
    MismatchTerm term = MismatchTerm::Magnetisation;
    try {
      term = parseNamed(kMismatchTermNames, piece.substr(0, equals), "term");
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(std::string(option) + ": " + error.what());
    }
    std::string number = piece.substr(equals + 1);
    const bool percent = !number.empty() && number.back() == '%';
    if (percent)
      number.pop_back();
    char* end = nullptr;
    const double value = std::strtod(number.c_str(), &end);
    if (number.empty() || *end != '\0' || !std::isfinite(value)) {
      throw std::invalid_argument(std::string(option) + ": '" + piece +
                                  "' has no number after '='");
    }
    if (term == MismatchTerm::FlowPhase && percent) {
      throw std::invalid_argument(std::string(option) +
                                  ": flow-phase is in seconds (e.g. flow-phase=0.05), not %");
    }
    mismatch[term] = percent ? value / 100.0 : value;
    if (given)
      given->push_back(term);
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  try {
    mismatch.validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string(option) + ": " + error.what());
  }
  return mismatch;
}

} // namespace mrnav
