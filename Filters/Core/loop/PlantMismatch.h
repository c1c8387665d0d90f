#pragma once

// What the plant knows and the controller does not (PHYSICS.md, "Model error
// and the verdict"). The controller, the setpoint and the feed-forward keep
// the nominal model; the plant moves the sphere with these values. Factors
// are relative (1 + value): magnetisation and gradient scale the magnetic
// force, drag the blood's viscosity as the drag sees it, sphere-radius the
// sphere (its force ∝ r³, drag ∝ r, mass and room at the wall), and
// flow-amplitude the blood's velocity; flow-phase shifts the cardiac cycle
// the plant sees, in seconds. The corridor stays the plan's.

#include "NamedValues.h"

#include <string>
#include <vector>

namespace mrnav {

enum class MismatchTerm
{
  Magnetisation,
  Drag,
  SphereRadius,
  FlowAmplitude,
  FlowPhase,
  Gradient
};

inline constexpr NamedValue<MismatchTerm> kMismatchTermNames[] = {
  { MismatchTerm::Magnetisation, "magnetisation", "magnetisation" },
  { MismatchTerm::Drag, "drag", "drag" },
  { MismatchTerm::SphereRadius, "sphere-radius", "sphere radius" },
  { MismatchTerm::FlowAmplitude, "flow-amplitude", "flow amplitude" },
  { MismatchTerm::FlowPhase, "flow-phase", "flow phase" },
  { MismatchTerm::Gradient, "gradient", "gradient" },
};

struct PlantMismatch
{
  double magnetisation = 0.0; ///< relative
  double drag = 0.0;          ///< relative
  double sphereRadius = 0.0;  ///< relative
  double flowAmplitude = 0.0; ///< relative
  double flowPhase_s = 0.0;   ///< [s]
  double gradient = 0.0;      ///< relative

  double& operator[](MismatchTerm term);
  double operator[](MismatchTerm term) const;
  bool isNone() const;
  /// Every factor positive (a relative value above −100 %), the phase finite;
  /// throws std::invalid_argument naming the term.
  void validate() const;
  /// "magnetisation=-3%,flow-phase=0.05" with only the terms that are not
  /// zero; "none" when all are.
  std::string text() const;
  /// Every term as NAME=VALUE (relative ones in %, with their sign when
  /// `signedValues`), those that are zero too unless `skipZero`.
  std::string termsText(bool signedValues, bool skipZero) const;
};

/// Parses "NAME=VALUE[,NAME=VALUE...]": relative terms as "-3%" or "-0.03",
/// flow-phase in seconds ("0.05"); "" or "none" is no mismatch. Throws
/// std::invalid_argument naming the piece that is wrong and what is expected.
/// `given`, when not null, receives the terms the text names.
PlantMismatch parsePlantMismatch(const std::string& text,
                                 const char* option = "--mismatch",
                                 std::vector<MismatchTerm>* given = nullptr);

} // namespace mrnav
