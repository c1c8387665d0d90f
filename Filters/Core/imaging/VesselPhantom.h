// Synthetic MR angiogram of known geometry: a bright tube (or tree of tubes)
// on darker tissue, for tests and the demo. Everything is in SI (metres).
#pragma once

#include "NamedValues.h"
#include "PhysicalConstants.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrnav {

enum class PhantomShape
{
  Straight,    ///< straight tube along the volume's third axis
  Helix,       ///< helical tube around the third axis
  SCurve,      ///< S-shaped tube whose radius varies along its length
  Bifurcation, ///< trunk that splits into two daughter branches (Murray's law)
  Aneurysm,    ///< straight tube with a saccular bulge (a sphere) on one side
};

/// "straight", "helix", "s-curve", "bifurcation" and "aneurysm".
inline constexpr NamedValue<PhantomShape> kPhantomShapeNames[] = {
  { PhantomShape::Straight, "straight", "Straight" },
  { PhantomShape::Helix, "helix", "Helix" },
  { PhantomShape::SCurve, "s-curve", "S-curve" },
  { PhantomShape::Bifurcation, "bifurcation", "Bifurcation" },
  { PhantomShape::Aneurysm, "aneurysm", "Aneurysm" },
};
PhantomShape ParsePhantomShape(const std::string& name);
const char* PhantomShapeName(PhantomShape shape);

struct VesselPhantomParameters
{
  PhantomShape shape = PhantomShape::SCurve;
  /// Voxel counts along the three index axes.
  std::array<int, 3> dimensions{ 64, 64, 40 };
  /// Voxel size in m; thick slices (third axis) are typical of MR angiography.
  Eigen::Vector3d spacing_m{ 0.5e-3, 0.5e-3, 1.2e-3 };
  /// Patient position (LPS, m) of the centre of voxel (0, 0, 0).
  Eigen::Vector3d origin_m{ 0.0, 0.0, 0.0 };
  /// Columns are the patient directions of the three index axes (orthonormal).
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
  /// Lumen radius at the injection end, m.
  double radius_m = 3.0e-3;
  /// Radius at the far end for shapes with varying radius (S-curve), m.
  double endRadius_m = 1.8e-3;
  /// Helix radius and pitch per turn, m; also the S-curve's lateral swing.
  double helixRadius_m = 8.0e-3;
  double helixPitch_m = 20.0e-3;
  /// Angle between each daughter branch and the trunk axis, rad.
  double branchAngle_rad = 28.6 * constants::pi / 180.0;
  /// Radius of the aneurysm's sphere, m; its centre lies half that radius
  /// beyond the tube's wall, halfway along the tube, on the first axis.
  double aneurysmRadius_m = 4.5e-3;
  double lumenIntensity = 1000.0;
  double tissueIntensity = 200.0;
  /// Standard deviation of each Gaussian channel before taking the magnitude
  /// (Rician noise, as MR magnitude images have).
  double noiseSigma = 20.0;
  /// Peak relative amplitude of a smooth multiplicative coil-sensitivity bias.
  double biasAmplitude = 0.0;
  std::uint64_t seed = 1;
  /// Spacing of the exact centerline samples, m.
  double centerlineSpacing_m = 0.25e-3;
};

/// One path of the exact centerline, injection end first, patient LPS (m).
struct PhantomCenterlinePath
{
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> radius_m;
};

struct VesselPhantomResult
{
  std::array<int, 3> dimensions{ 0, 0, 0 };
  Eigen::Vector3d spacing_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();
  /// Voxel intensities, first index fastest (VTK order).
  std::vector<float> intensities;
  /// One path per outlet; a bifurcation has two that share the trunk.
  std::vector<PhantomCenterlinePath> centerline;

  /// Patient position of the continuous index (i, j, k).
  Eigen::Vector3d IndexToPatient(const Eigen::Vector3d& index) const;
  Eigen::Vector3d PatientToIndex(const Eigen::Vector3d& point_m) const;
};

/// Builds the phantom. Throws std::invalid_argument for unusable parameters
/// (non-positive sizes, a vessel wider than the volume, a non-orthonormal
/// direction matrix, ...).
VesselPhantomResult MakeVesselPhantom(const VesselPhantomParameters& parameters);

} // namespace mrnav
