// Writes the seed corpus of fuzz_igtl_stream (corpus/fuzz_igtl_stream/):
// messages packed by OpenIGTLink 1.11's own message classes, as the
// navigator's peers send them (3D Slicer's TRANSFORM, PLUS's TDATA and
// CMD_<uid> command strings, STATUS, the navigator's NDARRAY gradient, other
// types it skips), a few broken on purpose (bad CRC, a v3 header, cut short,
// not OpenIGTLink) and whole streams of several. Fixed timestamps, so the
// output is the same on every run.
//
//   make_igtl_corpus DIR          write the seeds into DIR
//   make_igtl_corpus --check DIR  exit 1 unless DIR holds them byte for byte
//                                 (a ctest test, label fuzz)
#include "IgtlLinkInternal.h"

#include <igtlImageMessage.h>
#include <igtlPointMessage.h>
#include <igtlPositionMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTrackingDataMessage.h>
#include <igtlTransformMessage.h>
#include <igtl_capability.h>
#include <igtl_header.h>
#include <igtl_ndarray.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace {

using Bytes = std::vector<std::uint8_t>;

// 2023-11-14 22:13:20 UTC and a quarter second.
constexpr unsigned kSeconds = 1700000000u, kFraction = 0x40000000u;

Bytes packed(igtl::MessageBase* m, const char* device, bool stamped = true)
{
  m->SetDeviceName(device);
  m->SetTimeStamp(stamped ? kSeconds : 0, stamped ? kFraction : 0);
  m->Pack();
  const auto* p = static_cast<const std::uint8_t*>(m->GetPackPointer());
  return Bytes(p, p + m->GetPackSize());
}

Bytes transform(const char* device, float x, float y, float z, bool rotated, bool stamped)
{
  igtl::TransformMessage::Pointer m = igtl::TransformMessage::New();
  igtl::Matrix4x4 matrix;
  igtl::IdentityMatrix(matrix);
  if (rotated) { // 90 degrees about z
    matrix[0][0] = 0;
    matrix[0][1] = -1;
    matrix[1][0] = 1;
    matrix[1][1] = 0;
  }
  matrix[0][3] = x;
  matrix[1][3] = y;
  matrix[2][3] = z;
  m->SetMatrix(matrix);
  return packed(m, device, stamped);
}

Bytes position(int packType)
{
  igtl::PositionMessage::Pointer m = igtl::PositionMessage::New();
  m->SetPackType(packType);
  m->SetPosition(-12.5f, 3.25f, 40.0f);
  m->SetQuaternion(0.0f, 0.0f, 0.0f, 1.0f);
  return packed(m, "Tracker");
}

// PLUS's tracking data: one frame of several tools.
Bytes trackingData(bool stamped)
{
  igtl::TrackingDataMessage::Pointer m = igtl::TrackingDataMessage::New();
  const char* names[] = { "StylusToTracker", "ProbeToTracker" };
  for (int i = 0; i < 2; ++i) {
    igtl::TrackingDataElement::Pointer e = igtl::TrackingDataElement::New();
    e->SetName(names[i]);
    e->SetType(igtl::TrackingDataElement::TYPE_6D);
    igtl::Matrix4x4 matrix;
    igtl::IdentityMatrix(matrix);
    matrix[0][3] = 10.0f * float(i + 1);
    matrix[1][3] = -5.0f;
    matrix[2][3] = 2.5f;
    e->SetMatrix(matrix);
    m->AddTrackingDataElement(e);
  }
  return packed(m, "TrackedFrame", stamped);
}

// NDARRAY of any shape, by the igtl_ndarray C API (igtl::NDArrayMessage of
// 1.11 leaks and mismatches new[]/delete).
class AnyNDArrayMessage : public igtl::MessageBase
{
public:
  typedef AnyNDArrayMessage Self;
  typedef igtl::MessageBase Superclass;
  typedef igtl::SmartPointer<Self> Pointer;
  typedef igtl::SmartPointer<const Self> ConstPointer;
  igtlTypeMacro(AnyNDArrayMessage, igtl::MessageBase);
  igtlNewMacro(AnyNDArrayMessage);

  void set(int type, std::vector<igtl_uint16> sizes)
  {
    type_ = type;
    sizes_ = std::move(sizes);
  }

protected:
  AnyNDArrayMessage() { m_DefaultBodyType = "NDARRAY"; }
  ~AnyNDArrayMessage() override = default;

  int GetBodyPackSize() override
  {
    igtl_ndarray_info info = makeInfo();
    const int size = int(igtl_ndarray_get_size(&info, IGTL_TYPE_PREFIX_NONE));
    igtl_ndarray_free_info(&info);
    return size;
  }
  int PackBody() override
  {
    AllocatePack();
    igtl_ndarray_info info = makeInfo();
    int ok = info.array ? igtl_ndarray_pack(&info, m_Body, IGTL_TYPE_PREFIX_NONE) : 0;
    igtl_ndarray_free_info(&info);
    return ok;
  }
  int UnpackBody() override { return 0; }

private:
  igtl_ndarray_info makeInfo()
  {
    igtl_ndarray_info info;
    igtl_ndarray_init_info(&info);
    info.type = igtl_uint8(type_);
    info.dim = igtl_uint8(sizes_.size());
    if (igtl_ndarray_alloc_info(&info, sizes_.data())) {
      // Distinct bytes in every element (the data after the type, dim and sizes).
      auto* bytes = static_cast<std::uint8_t*>(info.array);
      const std::size_t total =
        std::size_t(igtl_ndarray_get_size(&info, IGTL_TYPE_PREFIX_NONE)) - 2 - 2 * info.dim;
      for (std::size_t i = 0; i < total; ++i)
        bytes[i] = std::uint8_t(i * 37 + 1);
    }
    return info;
  }

  int type_ = IGTL_NDARRAY_STYPE_TYPE_FLOAT32;
  std::vector<igtl_uint16> sizes_;
};

Bytes gradient(double gx, double gy, double gz)
{
  mrnav::link::detail::Vector3NDArrayMessage::Pointer m =
    mrnav::link::detail::Vector3NDArrayMessage::New();
  m->setValues(Eigen::Vector3d(gx, gy, gz));
  return packed(m, "Gradients");
}

Bytes ndarray(int type, std::vector<igtl_uint16> sizes)
{
  AnyNDArrayMessage::Pointer m = AnyNDArrayMessage::New();
  m->set(type, std::move(sizes));
  return packed(m, "Gradients");
}

Bytes status(int code, const char* name, const char* text, const char* device = "Scanner")
{
  igtl::StatusMessage::Pointer m = igtl::StatusMessage::New();
  m->SetCode(code);
  m->SetSubCode(0);
  m->SetErrorName(name);
  m->SetStatusString(text);
  return packed(m, device);
}

Bytes string(const char* device, const std::string& text, int encoding = 3)
{
  igtl::StringMessage::Pointer m = igtl::StringMessage::New();
  std::string copy = text; // 1.11 takes a non-const reference
  m->SetString(copy);
  m->SetEncoding(igtl_uint16(encoding));
  return packed(m, device);
}

Bytes image()
{
  igtl::ImageMessage::Pointer m = igtl::ImageMessage::New();
  m->SetDimensions(4, 4, 1);
  m->SetSpacing(1.0f, 1.0f, 5.0f);
  m->SetScalarTypeToUint8();
  m->AllocateScalars();
  auto* voxels = static_cast<std::uint8_t*>(m->GetScalarPointer());
  for (int i = 0; i < 16; ++i)
    voxels[i] = std::uint8_t(16 * i);
  return packed(m, "Image");
}

Bytes point()
{
  igtl::PointMessage::Pointer m = igtl::PointMessage::New();
  igtl::PointElement::Pointer e = igtl::PointElement::New();
  e->SetName("Target");
  e->SetGroupName("Fiducials");
  e->SetRGBA(255, 0, 0, 255);
  e->SetPosition(1.0f, 2.0f, 3.0f);
  e->SetRadius(2.0f);
  e->SetOwner("Image");
  m->AddPointElement(e);
  return packed(m, "Points");
}

// CAPABILITY by the igtl_capability C API (igtl::CapabilityMessage of 1.11
// leaks its igtl_capability_info on every Pack).
class TypesCapabilityMessage : public igtl::MessageBase
{
public:
  typedef TypesCapabilityMessage Self;
  typedef igtl::MessageBase Superclass;
  typedef igtl::SmartPointer<Self> Pointer;
  typedef igtl::SmartPointer<const Self> ConstPointer;
  igtlTypeMacro(TypesCapabilityMessage, igtl::MessageBase);
  igtlNewMacro(TypesCapabilityMessage);

  void setTypes(std::vector<std::string> types) { types_ = std::move(types); }

protected:
  TypesCapabilityMessage() { m_DefaultBodyType = "CAPABILITY"; }
  ~TypesCapabilityMessage() override = default;

  int GetBodyPackSize() override { return int(types_.size()) * IGTL_HEADER_TYPE_SIZE; }
  int PackBody() override
  {
    AllocatePack();
    igtl_capability_info info;
    igtl_capability_init_info(&info);
    if (!igtl_capability_alloc_info(&info, int(types_.size())))
      return 0;
    for (std::size_t i = 0; i < types_.size(); ++i)
      std::strncpy(
        reinterpret_cast<char*>(info.typenames[i]), types_[i].c_str(), IGTL_HEADER_TYPE_SIZE);
    const int ok = igtl_capability_pack(&info, m_Body);
    igtl_capability_free_info(&info);
    return ok;
  }
  int UnpackBody() override { return 0; }

private:
  std::vector<std::string> types_;
};

Bytes capability()
{
  TypesCapabilityMessage::Pointer m = TypesCapabilityMessage::New();
  m->setTypes({ "TRANSFORM", "POSITION", "TDATA", "STATUS", "STRING" });
  return packed(m, "Tracker");
}

Bytes getTransform()
{
  igtl::GetTransformMessage::Pointer m = igtl::GetTransformMessage::New();
  return packed(m, "Tracker");
}

Bytes getStatus()
{
  igtl::GetStatusMessage::Pointer m = igtl::GetStatusMessage::New();
  return packed(m, "Scanner");
}

Bytes join(std::initializer_list<Bytes> parts)
{
  Bytes all;
  for (const Bytes& p : parts)
    all.insert(all.end(), p.begin(), p.end());
  return all;
}

std::vector<std::pair<std::string, Bytes>> seeds()
{
  const Bytes slicer = transform("Tracker", 1.5f, -2.0f, 30.25f, false, true);
  const Bytes command =
    string("CMD_17", "<Command Name=\"StartNavigation\" Plan=\"plan-aorta\" Override=\"0\"/>");
  const Bytes plusRecording =
    string("CMD_3",
           "<Command Name=\"StartRecording\" OutputFilename=\"capture &amp; &quot;1&quot;.mha\"/>");
  const Bytes ack = string(
    "ACK_17", "<CommandReply Name=\"StartNavigation\" Status=\"SUCCESS\" Message=\"started\"/>");
  const Bytes ackFail = string(
    "ACK_3", "<CommandReply Name=\"StartRecording\" Status=\"FAIL\" Message=\"no &lt;disk&gt;\"/>");
  const Bytes tdata = trackingData(false);

  std::vector<std::pair<std::string, Bytes>> out = {
    { "transform", slicer },
    { "transform-rotated-no-timestamp", transform("Probe", -40.0f, 12.0f, 0.5f, true, false) },
    { "position-all", position(igtl::PositionMessage::ALL) },
    { "position-only", position(igtl::PositionMessage::POSITION_ONLY) },
    { "position-quaternion3", position(igtl::PositionMessage::WITH_QUATERNION3) },
    { "tdata-plus", tdata },
    { "tdata-stamped", trackingData(true) },
    { "ndarray-gradient", gradient(12.5, -3.0, 0.0) },
    { "ndarray-2x3-float32", ndarray(IGTL_NDARRAY_STYPE_TYPE_FLOAT32, { 2, 3 }) },
    { "ndarray-3x1-float64", ndarray(IGTL_NDARRAY_STYPE_TYPE_FLOAT64, { 3, 1 }) },
    { "status-ok", status(1, "", "") },
    { "status-error", status(13, "CONFIG_ERROR", "gradient amplifier offline") },
    { "string-ascii", string("Operator", "pause at the bifurcation") },
    { "string-utf8", string("Operator", "d\xC3\xA9j\xC3\xA0 vu \xE2\x9C\x93", 106) },
    { "command-plus", plusRecording },
    { "command-start", command },
    { "command-reply", ack },
    { "command-reply-fail", ackFail },
    { "command-bad-xml", string("CMD_9", "<Command Name=\"Stop\"") },
    { "command-no-name", string("CMD_10", "<Command Plan=\"x\"/>") },
    { "image", image() },
    { "point", point() },
    { "capability", capability() },
    { "get-transform", getTransform() },
    { "get-status", getStatus() },
  };

  // Broken on purpose.
  Bytes badCrc = slicer;
  badCrc.back() ^= 0x01;
  out.push_back({ "transform-bad-crc", badCrc });
  Bytes v3 = slicer; // header version 2: a protocol v3 peer
  v3[1] = 2;
  out.push_back({ "transform-header-v2", v3 });
  out.push_back({ "transform-cut-short", Bytes(slicer.begin(), slicer.end() - 20) });
  const std::string http = "GET / HTTP/1.1\r\nHost: 127.0.0.1:18944\r\n\r\n"
                           "0123456789012345678901234567890123456789";
  out.push_back({ "not-openigtlink", Bytes(http.begin(), http.end()) });

  // Streams: PLUS interleaving types the navigator skips; a session as the
  // navigator sees it; a bad header after good messages.
  out.push_back({ "stream-plus",
                  join({ capability(),
                         tdata,
                         image(),
                         status(1, "", "connected"),
                         tdata,
                         plusRecording,
                         point(),
                         tdata }) });
  out.push_back({ "stream-session",
                  join({ command,
                         slicer,
                         gradient(1.0, 2.0, 3.0),
                         slicer,
                         ack,
                         status(1, "", "navigation stopped"),
                         getStatus() }) });
  out.push_back(
    { "stream-then-garbage", join({ slicer, badCrc, slicer, Bytes(http.begin(), http.end()) }) });
  return out;
}

bool readFile(const std::string& path, Bytes* out)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const bool check = argc == 3 && std::strcmp(argv[1], "--check") == 0;
  if (argc != 2 && !check) {
    std::fprintf(stderr, "usage: %s [--check] DIR\n", argv[0]);
    return 2;
  }
  mrnav::link::detail::initialiseIgtl();
  const std::string dir = argv[argc - 1];
  int failures = 0;
  for (const auto& [name, bytes] : seeds()) {
    const std::string path = dir + "/" + name;
    if (check) {
      Bytes onDisk;
      if (!readFile(path, &onDisk) || onDisk != bytes) {
        std::fprintf(stderr,
                     "%s: missing or not what OpenIGTLink packs (rerun %s %s)\n",
                     path.c_str(),
                     argv[0],
                     dir.c_str());
        ++failures;
      }
      continue;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "%s: cannot write\n", path.c_str());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
