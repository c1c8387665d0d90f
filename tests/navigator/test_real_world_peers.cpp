// The navigator against OpenIGTLink peers that MRNav did not write: each
// peer here builds its bytes from the OpenIGTLink v2 specification (the
// 58-byte header: version, type, device, timestamp, body size, CRC-64; the
// bodies of TRANSFORM, TDATA, STATUS, IMAGE, POINT, CAPABILITY, GET_*) on a
// raw POSIX socket, as trackers, PLUS and example programs behave: no
// timestamps, other message types interleaved, other device names, a stream
// that goes silent and closes. Only the CRC comes from libopenigtlink.
// In each case the navigator stops or refuses as stated, the peer receives
// the zero gradient, the message is whole, the JSON report says the stop and
// the exit status is the documented one (CLI.md).

#include "IgtlScannerLink.h"
#include "NavigationSimulator.h"
#include "NavigatorReport.h"
#include "RealtimeNavigator.h"
#include "StraightScenario.h"

#include <igtl_util.h>

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <future>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace mrnav;
using Bytes = std::vector<std::uint8_t>;

// ------------------------------------------------------------ the wire format

void put16(Bytes& b, std::uint16_t v)
{
  b.push_back(std::uint8_t(v >> 8));
  b.push_back(std::uint8_t(v));
}

void put64(Bytes& b, std::uint64_t v)
{
  for (int i = 7; i >= 0; --i)
    b.push_back(std::uint8_t(v >> (8 * i)));
}

void putFloat(Bytes& b, float f)
{
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  for (int i = 3; i >= 0; --i)
    b.push_back(std::uint8_t(v >> (8 * i)));
}

void putText(Bytes& b, const std::string& s, std::size_t field)
{
  for (std::size_t i = 0; i < field; ++i)
    b.push_back(i < s.size() ? std::uint8_t(s[i]) : 0);
}

// The header timestamp: seconds since 1970 in the upper 32 bits, the
// fraction (2^-32 s) in the lower; 0 is "no timestamp".
std::uint64_t stamp(double t_s)
{
  if (t_s <= 0.0)
    return 0;
  const double whole = std::floor(t_s);
  return (std::uint64_t(whole) << 32) | std::uint64_t((t_s - whole) * 4294967296.0);
}

double wallNow()
{
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

Bytes message(const std::string& type,
              const std::string& device,
              std::uint64_t timestamp,
              const Bytes& body,
              std::uint16_t version = 1)
{
  Bytes m;
  put16(m, version);
  putText(m, type, 12);
  putText(m, device, 20);
  put64(m, timestamp);
  put64(m, body.size());
  put64(m, crc64(const_cast<unsigned char*>(body.data()), body.size(), 0ULL));
  m.insert(m.end(), body.begin(), body.end());
  return m;
}

// The 3x4 upper part of the matrix, column by column (R11 R21 R31 ... TX TY TZ).
void putMatrix(Bytes& b, const Eigen::Vector3d& position_mm)
{
  const float columns[12] = { 1,
                              0,
                              0,
                              0,
                              1,
                              0,
                              0,
                              0,
                              1,
                              float(position_mm.x()),
                              float(position_mm.y()),
                              float(position_mm.z()) };
  for (float f : columns)
    putFloat(b, f);
}

Bytes transform(const std::string& device, std::uint64_t timestamp, const Eigen::Vector3d& mm)
{
  Bytes body;
  putMatrix(body, mm);
  return message("TRANSFORM", device, timestamp, body);
}

// TDATA (as PLUS sends): per tool its name (20), type (1 byte: 2 = 6D),
// a reserved byte and the 3x4 matrix.
Bytes trackingData(std::uint64_t timestamp,
                   const std::vector<std::pair<std::string, Eigen::Vector3d>>& tools)
{
  Bytes body;
  for (const auto& [name, mm] : tools) {
    putText(body, name, 20);
    body.push_back(2);
    body.push_back(0);
    putMatrix(body, mm);
  }
  return message("TDATA", "Tracker", timestamp, body);
}

Bytes status(std::uint64_t timestamp, const std::string& text)
{
  Bytes body;
  put16(body, 1); // OK
  put64(body, 0); // subcode
  putText(body, "", 20);
  body.insert(body.end(), text.begin(), text.end());
  body.push_back(0);
  return message("STATUS", "Scanner", timestamp, body);
}

// Messages the navigator does not read: it must skip them whole.
std::vector<Bytes> otherMessages(std::uint64_t timestamp)
{
  std::vector<Bytes> out;
  // IMAGE: the 72-byte image header (v1) and 4x4x1 uint8 voxels.
  Bytes image;
  put16(image, 1);    // image header version
  image.push_back(1); // scalar components
  image.push_back(3); // uint8
  image.push_back(2); // little endian
  image.push_back(1); // RAS
  for (int i = 0; i < 3; ++i)
    put16(image, i < 2 ? 4 : 1); // size
  for (int i = 0; i < 12; ++i)
    putFloat(image, i % 4 == 0 ? 1.0f : 0.0f); // normals, origin
  for (int i = 0; i < 3; ++i)
    put16(image, 0); // subvolume offset
  for (int i = 0; i < 3; ++i)
    put16(image, i < 2 ? 4 : 1); // subvolume size
  image.resize(image.size() + 16, 0x7f);
  out.push_back(message("IMAGE", "Scan", timestamp, image));
  out.push_back(status(timestamp, "scanner ready"));
  // POINT: name (64), group (32), RGBA, xyz, diameter, owner (20).
  Bytes point;
  putText(point, "Fiducial", 64);
  putText(point, "Landmark", 32);
  point.insert(point.end(), { 255, 0, 0, 255 });
  for (float f : { 1.0f, 2.0f, 3.0f, 1.0f })
    putFloat(point, f);
  putText(point, "", 20);
  out.push_back(message("POINT", "Fiducials", timestamp, point));
  Bytes capability;
  for (const char* t : { "TRANSFORM", "STATUS", "IMAGE" })
    putText(capability, t, 12);
  out.push_back(message("CAPABILITY", "Scanner", timestamp, capability));
  for (const char* t : { "GET_TRANSFORM", "GET_STATUS", "GET_CAPABIL" })
    out.push_back(message(std::string(t).substr(0, 12), "Scanner", timestamp, {}));
  return out;
}

// ------------------------------------------------------------------ the peer

// What the peer heard from the navigator.
struct Heard
{
  std::vector<Eigen::Vector3d> gradients_mT_per_m;
  std::vector<std::string> statuses;
  bool sawStop = false;
  double maxGradient = 0.0;
};

class Peer
{
public:
  explicit Peer(int fd) : fd_(fd)
  {
    int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~Peer() { close(); }
  void close()
  {
    if (fd_ >= 0)
      ::close(fd_);
    fd_ = -1;
  }
  bool send(const Bytes& m)
  {
    std::size_t done = 0;
    while (done < m.size()) {
      const ssize_t n = ::send(fd_, m.data() + done, m.size() - done, MSG_NOSIGNAL);
      if (n <= 0)
        return false;
      done += std::size_t(n);
    }
    return true;
  }
  // Reads for `seconds` (or until the navigator's stop was heard with
  // untilStop), decoding NDARRAY and STATUS by hand.
  void listen(double seconds, bool untilStop = false)
  {
    const double until = wallNow() + seconds;
    while (fd_ >= 0 && !(untilStop && heard.sawStop)) {
      const int wait = int(std::max(0.0, until - wallNow()) * 1e3);
      pollfd p = { fd_, POLLIN, 0 };
      if (::poll(&p, 1, wait) <= 0)
        return;
      std::uint8_t chunk[4096];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0)
        return;
      rx_.insert(rx_.end(), chunk, chunk + n);
      parse();
    }
  }
  Heard heard;

private:
  static std::uint64_t get64(const std::uint8_t* p)
  {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v = (v << 8) | p[i];
    return v;
  }
  void parse()
  {
    while (rx_.size() >= 58) {
      const std::uint64_t size = get64(rx_.data() + 42);
      if (rx_.size() < 58 + size)
        return;
      const std::string type(reinterpret_cast<const char*>(rx_.data() + 2),
                             strnlen(reinterpret_cast<const char*>(rx_.data() + 2), 12));
      const std::uint8_t* body = rx_.data() + 58;
      if (type == "NDARRAY" && size >= 24) {
        Eigen::Vector3d g;
        for (int i = 0; i < 3; ++i) {
          const std::uint64_t bits = get64(body + size - 24 + 8 * i);
          std::memcpy(&g[i], &bits, 8);
        }
        heard.gradients_mT_per_m.push_back(g);
        heard.maxGradient = std::max(heard.maxGradient, g.cwiseAbs().maxCoeff());
      } else if (type == "STATUS" && size > 30) {
        const std::string text(reinterpret_cast<const char*>(body + 30),
                               strnlen(reinterpret_cast<const char*>(body + 30), size - 30));
        heard.statuses.push_back(text);
        if (text.rfind("stopped: ", 0) == 0)
          heard.sawStop = true;
      }
      rx_.erase(rx_.begin(), rx_.begin() + std::ptrdiff_t(58 + size));
    }
  }
  int fd_;
  Bytes rx_;
};

int freePort()
{
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a = {};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t length = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length);
  ::close(fd);
  return ntohs(a.sin_port);
}

// A scanner's server socket (the navigator connects): bound, listening.
int serverSocket(int* port)
{
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a = {};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::listen(fd, 1);
  socklen_t length = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length);
  *port = ntohs(a.sin_port);
  return fd;
}

int connectTo(int port, double timeout_s)
{
  const double until = wallNow() + timeout_s;
  for (;;) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a = {};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0)
      return fd;
    ::close(fd);
    if (wallNow() > until)
      return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// ------------------------------------------------------------ the scenarios

enum class Ending
{
  WaitForStop,    // keep reading until the navigator says it stopped
  SilentThenClose // stop sending, say nothing for 1 s, then close
};

// What the peer sends at sample i (every T_p), for at most `frames` samples.
using Frame = std::function<std::vector<Bytes>(int i)>;

struct Outcome
{
  RealtimeReport report;
  Heard heard;
  std::string json;
  int exitStatus = -1;
};

Outcome fly(const NavigationModel& model,
            bool navigatorListens,
            int frames,
            const Frame& frame,
            Ending ending = Ending::WaitForStop,
            const std::string& device = "",
            const std::string& safetyOverride = "")
{
  Outcome out;
  IgtlLinkOptions linkOptions;
  linkOptions.connectTimeout_s = 5.0;
  linkOptions.positionDevice = device;
  int listenFd = -1;
  if (navigatorListens) {
    linkOptions.listen = true;
    linkOptions.port = freePort();
  } else {
    listenFd = serverSocket(&linkOptions.port);
  }
  std::atomic<bool> navigatorDone{ false };
  auto peerTask = std::async(std::launch::async, [&]() -> Heard {
    int fd = navigatorListens ? connectTo(linkOptions.port, 5.0) : -1;
    if (!navigatorListens) {
      pollfd p = { listenFd, POLLIN, 0 };
      if (::poll(&p, 1, 5000) == 1)
        fd = ::accept(listenFd, nullptr, nullptr);
    }
    if (fd < 0)
      return {};
    Peer peer(fd);
    for (int i = 0; i < frames && !peer.heard.sawStop; ++i) {
      for (const Bytes& m : frame(i))
        if (!peer.send(m))
          return peer.heard;
      peer.listen(0.1, true);
    }
    if (ending == Ending::SilentThenClose) {
      peer.listen(1.0);
      peer.close();
      return peer.heard;
    }
    // Bounded: the navigator's time limit is 20 s.
    for (int k = 0; k < 250 && !peer.heard.sawStop && !navigatorDone.load(); ++k)
      peer.listen(0.1, true);
    peer.listen(0.2); // whatever follows the stop
    return peer.heard;
  });
  std::string error;
  std::unique_ptr<IgtlScannerLink> link = IgtlScannerLink::open(linkOptions, &error);
  EXPECT_TRUE(link) << error;
  if (link) {
    RealtimeOptions realtime;
    realtime.reconnectFor_s = 0.5;
    realtime.firstPositionTimeout_s = 3.0;
    realtime.safetyOverride = safetyOverride;
    RealtimeNavigator navigator(model, *link, realtime);
    out.report = navigator.run();
  }
  navigatorDone.store(true);
  out.heard = peerTask.get();
  link.reset();
  if (listenFd >= 0)
    ::close(listenFd);
  out.json = navigatorReportJson(out.report, nullptr, -1.0, "none", "none");
  out.exitStatus = navigatorExitStatus(out.report);
  const RealtimeReport& r = out.report;
  std::cout << terminationReasonName(r.stoppedReason) << " (" << r.message << "), "
            << r.positionsUsed << " updates, in " << r.messagesIn << ", without timestamp "
            << r.positionsWithoutTimestamp << ", garbled " << r.garbledMessages << ", exit "
            << out.exitStatus << "\n";
  return out;
}

// Stopped (or refused) as stated, zero delivered, the message whole in the
// report and in the peer's STATUS, the JSON saying so, the exit status.
void expectAccounted(const Outcome& out,
                     TerminationReason reason,
                     const std::string& words,
                     int exitStatus,
                     bool zeroReachesThePeer = true)
{
  const RealtimeReport& r = out.report;
  EXPECT_EQ(terminationReasonName(r.stoppedReason), terminationReasonName(reason)) << r.message;
  EXPECT_NE(r.message.find(words), std::string::npos) << r.message;
  EXPECT_EQ(r.finalGradient_T_per_m.norm(), 0.0);
  if (zeroReachesThePeer) {
    EXPECT_TRUE(r.zeroDelivered);
    ASSERT_FALSE(out.heard.gradients_mT_per_m.empty()) << "the peer got no gradient at all";
    EXPECT_EQ(out.heard.gradients_mT_per_m.back().norm(), 0.0) << "the last gradient is not zero";
    ASSERT_FALSE(out.heard.statuses.empty());
    EXPECT_NE(out.heard.statuses.back().find(r.message), std::string::npos)
      << "the STATUS message is not whole: " << out.heard.statuses.back();
  }
  EXPECT_NE(out.json.find("\"stopped_reason\" : \"" + terminationReasonName(reason) + "\""),
            std::string::npos)
    << out.json;
  EXPECT_NE(out.json.find("\"exit_status\" : " + std::to_string(exitStatus)), std::string::npos)
    << out.json;
  EXPECT_EQ(out.exitStatus, exitStatus);
}

Eigen::Vector3d alongThePath_mm(int i)
{
  return Eigen::Vector3d(std::min(i * 1.0, 20.0), 0.0, 0.0);
}

const NavigationModel& model()
{
  static const PathInterpolant path = mrnav_test::straightScenarioVessel();
  static const NavigationModel m(
    path, makeModelParameters(Preset::Physical), mrnav_test::straightScenarioOptions());
  return m;
}

TEST(RealWorldPeers, PositionsWithoutTimestampsAreHeardInBothRoles)
{
  for (const bool listens : { false, true }) {
    SCOPED_TRACE(listens ? "navigator --listen" : "navigator connects");
    const Outcome out = fly(model(), listens, 40, [](int i) {
      return std::vector<Bytes>{ transform("Tracker", 0, alongThePath_mm(i)) };
    });
    expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
    EXPECT_GT(out.report.positionsUsed, 10);
    EXPECT_EQ(out.report.stalePositions, 0);
    EXPECT_EQ(out.report.positionsWithoutTimestamp, out.report.messagesIn);
    EXPECT_NE(out.json.find("\"positions_without_timestamp\" : " +
                            std::to_string(out.report.positionsWithoutTimestamp)),
              std::string::npos);
  }
}

TEST(RealWorldPeers, AnOverriddenVerdictIsTheFirstStatusAndInTheReport)
{
  const Outcome out = fly(
    model(),
    false,
    40,
    [](int i) { return std::vector<Bytes>{ transform("Tracker", 0, alongThePath_mm(i)) }; },
    Ending::WaitForStop,
    "",
    "the corridor closes at s = 12 mm");
  expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
  ASSERT_GE(out.heard.statuses.size(), 2u);
  EXPECT_NE(out.heard.statuses.front().find("the corridor closes at s = 12 mm"), std::string::npos)
    << out.heard.statuses.front();
  EXPECT_NE(out.heard.statuses.front().find("--override-safety"), std::string::npos);
  EXPECT_NE(out.json.find("\"override_safety\" : true"), std::string::npos);
}

TEST(RealWorldPeers, TimestampsFromTheFutureAreCountedAndUsedAsReceived)
{
  const Outcome out = fly(model(), false, 40, [](int i) {
    return std::vector<Bytes>{ transform("Tracker", stamp(wallNow() + 5.0), alongThePath_mm(i)) };
  });
  expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
  EXPECT_EQ(out.report.futureTimestamps, out.report.messagesIn);
  EXPECT_GT(out.report.maxClockLead_ms, 4000.0);
  EXPECT_EQ(out.report.stalePositions, 0);
}

TEST(RealWorldPeers, AFirstPositionBeyondThePathsEndIsRefused)
{
  // A 50 mm circle about the origin, as a test client sends: far from the start.
  const Outcome out = fly(model(), true, 20, [](int i) {
    const double a = 0.1 * i;
    return std::vector<Bytes>{ transform(
      "Tracker", 0, Eigen::Vector3d(50.0 * std::cos(a), 0.0, 50.0 * std::sin(a))) };
  });
  expectAccounted(out,
                  TerminationReason::RefusedStart,
                  "the sphere is tracked at (50.0, 0.0, 0.0) mm, 50.0 mm from the path's start "
                  "(corridor radius 1.6 mm)",
                  2);
  EXPECT_EQ(out.report.positionsUsed, 0);
  EXPECT_EQ(out.heard.maxGradient, 0.0) << "a gradient other than zero was sent";
}

TEST(RealWorldPeers, AFirstPositionBeforeThePathsStartIsRefused)
{
  const Outcome out = fly(model(), false, 20, [](int) {
    return std::vector<Bytes>{ transform("Tracker", 0, Eigen::Vector3d(-5.0, 0.0, 0.0)) };
  });
  expectAccounted(out, TerminationReason::RefusedStart, "5.0 mm from the path's start", 2);
  EXPECT_EQ(out.heard.maxGradient, 0.0);
}

TEST(RealWorldPeers, BeyondEitherEndOfThePathIsACorridorExit)
{
  // Started well, then tracked 5 mm beyond the end (on the path's line) or
  // 5 mm before its start: out of the corridor, never "at the target".
  for (const double jump_mm : { 25.0, -5.0 }) {
    SCOPED_TRACE(jump_mm);
    const Outcome out = fly(model(), false, 30, [jump_mm](int i) {
      const Eigen::Vector3d p = i < 3 ? alongThePath_mm(i) : Eigen::Vector3d(jump_mm, 0, 0);
      return std::vector<Bytes>{ transform("Tracker", stamp(wallNow()), p) };
    });
    expectAccounted(out, TerminationReason::CorridorExit, "left the corridor", 1);
    EXPECT_FALSE(out.report.reachedTarget);
  }
}

TEST(RealWorldPeers, BesideTheTargetOutsideTheCorridorIsACorridorExit)
{
  // Along the path, then at the target's abscissa but 3 mm aside (corridor 1.6 mm).
  const Outcome out = fly(model(), false, 40, [](int i) {
    Eigen::Vector3d p = alongThePath_mm(i);
    if (i >= 18)
      p = Eigen::Vector3d(20.0, 3.0, 0.0);
    return std::vector<Bytes>{ transform("Tracker", 0, p) };
  });
  expectAccounted(out, TerminationReason::CorridorExit, "corridor radius 1.60 mm", 1);
  EXPECT_FALSE(out.report.reachedTarget);
}

TEST(RealWorldPeers, APeerThatGoesSilentAndClosesIsATrackingLoss)
{
  const Outcome out = fly(
    model(),
    false,
    5,
    [](int i) { return std::vector<Bytes>{ transform("Tracker", 0, alongThePath_mm(i)) }; },
    Ending::SilentThenClose);
  // The silence is seen (2 T_p) while the connection is still open: the
  // zero command reaches the peer before it closes.
  expectAccounted(out, TerminationReason::TrackingLoss, "tracking lost: no position for", 1);
}

TEST(RealWorldPeers, OtherMessageTypesInterleavedAreSkipped)
{
  const Outcome out = fly(model(), true, 40, [](int i) {
    std::vector<Bytes> m = otherMessages(stamp(wallNow()));
    m.insert(m.begin() + 2, transform("Tracker", stamp(wallNow()), alongThePath_mm(i)));
    return m;
  });
  expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
  EXPECT_EQ(out.report.garbledMessages, 0);
  EXPECT_GT(out.report.positionsUsed, 10);
}

TEST(RealWorldPeers, VersionOneHeadersAndAFullLengthDeviceName)
{
  // Header version 1 (protocol v1 and v2) with a 20-character device name
  // (no NUL in its field), a header version 2 (v3) message between: skipped.
  const std::string device = "TrackerToReference01";
  ASSERT_EQ(device.size(), 20u);
  const Outcome out = fly(
    model(),
    false,
    40,
    [&](int i) {
      Bytes v3;
      put16(v3, 2);
      return std::vector<Bytes>{ message("STATUS", "Scanner", 0, v3, 2),
                                 transform(device, 0, alongThePath_mm(i)) };
    },
    Ending::WaitForStop,
    device);
  expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
  EXPECT_GT(out.report.positionsUsed, 10);
}

TEST(RealWorldPeers, TrackingDataOfTheNamedToolAsPlusSendsIt)
{
  // TDATA with two tools; --device names the one that is the sphere. The
  // other tool stands still far away: following it would be refused.
  const Outcome out = fly(
    model(),
    false,
    40,
    [](int i) {
      return std::vector<Bytes>{ trackingData(
        stamp(wallNow()),
        { { "Stylus", Eigen::Vector3d(80.0, 0.0, 0.0) }, { "Sphere", alongThePath_mm(i) } }) };
    },
    Ending::WaitForStop,
    "Sphere");
  expectAccounted(out, TerminationReason::ReachedTarget, "reached the target", 0);
  EXPECT_GT(out.report.positionsUsed, 10);
  EXPECT_EQ(out.report.garbledMessages, 0);
}

} // namespace
