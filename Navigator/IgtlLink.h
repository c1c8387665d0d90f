#pragma once

// The navigator's scanner link: OpenIGTLink protocol version 2 over TCP
// (Debian libopenigtlink-dev 1.11). VTK-free; see the design's "One loop, two
// clocks". OpenIGTLink's message classes pack and unpack (CRC included); the
// transport is POSIX sockets (IgtlLink.cpp says why not igtl::ClientSocket /
// ServerSocket). The public header includes neither OpenIGTLink nor pugixml.
//
// Devices, messages and units (what this link sends and accepts):
//   * Positions: TRANSFORM (4x4 float32, translation = matrix column 3, identity
//     rotation when sent), POSITION (3 float32 [+ quaternion]) or TDATA (tracking
//     data: one or more named tools of 70 bytes, each a 3x4 float32 matrix; PLUS), in
//     mm in the LPS patient frame, as 3D Slicer and PLUS send them. float32 on the wire: about
//     1e-4 mm resolution at 1 m.
//   * Gradients: NDARRAY of 3 float64 [gx, gy, gz] (dim 1, size 3), in mT/m in
//     the scanner frame. Any other NDARRAY is reported Garbled.
//   * STATUS: code (igtl::StatusMessage codes 0..19, 1 = OK), error name (at most
//     19 characters) and a message string.
//   * STRING: free text (at most 65535 bytes; encoding 3 = US-ASCII, 106 = UTF-8
//     when a byte >= 0x80 is present).
//   * Commands, PLUS convention: STRING with device "CMD_<uid>" and body
//     <Command Name="StartNavigation" key="value" .../>; the reply is a STRING
//     with device "ACK_<uid>" and body
//     <CommandReply Name="StartNavigation" Status="SUCCESS|FAIL" Message="..."/>.
//     Attribute values are XML-escaped when written (pugixml) and unescaped when
//     read.
//   * Device names are at most 20 characters (the header field); a longer one is
//     refused (send returns false), so a uid is at most 16 characters.
//   * Timestamps travel in every header as seconds since the epoch + a 32-bit
//     fraction (2^-32 s); wallClock_s() is the clock they are expected on.
//   * Every other message type is read, discarded and reported as Other (no CRC
//     check). A header version other than 1 (protocol v3 headers) is Other too,
//     with `error` saying why.
//   * Garbled, and the connection goes on with the next message: bad CRC, a
//     body whose size or layout does not fit its type, a decoded type's body
//     over 1 MiB, bad command XML. Garbled and the connection closed: a header
//     that is not OpenIGTLink (version not 1 or 2, type name not printable, body
//     over 1 GiB), or the peer leaving mid-message.
//
// Threading: one Connection may be used by one receiving thread and any number
// of sending threads at once (sends are serialised by a mutex; receives are
// serialised too, but only one receiver makes sense). close() may be called from
// any thread: it wakes a blocked receive() at once. The Connection object must
// outlive every call on it (destroy it only after the other threads returned).
// Listener: accept() on one thread, close() from any thread wakes it.
//
// Nothing blocks without a bound: connect, accept, receive take a timeout; a
// send that cannot make progress for sendTimeout_s() (default 1 s; the peer
// does not read) fails, and closes the connection if part of the message went
// out (a half-sent message would desynchronise the stream).
// Host name resolution (getaddrinfo) is the one step not bounded by the
// timeout: pass numeric addresses ("127.0.0.1") for hard bounds.
//
// SIGPIPE: sends use MSG_NOSIGNAL (Linux) or SO_NOSIGPIPE (BSD/macOS); the
// library never touches the process's signal dispositions.
//
// Nothing throws across this API: failures are false / nullopt / nullptr and,
// where offered, an error string.
#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mrnav::link {

// Ack is an addition: a STRING with device ACK_<uid> (a CommandReply).
enum class MessageKind
{
  Position,
  Command,
  Gradient,
  Status,
  String,
  Other,
  Garbled,
  Ack
};

const char* toString(MessageKind kind);

// One tool of a TDATA message (tracking data, as PLUS sends).
struct TrackedTool
{
  std::string name; // the element's name (at most 20 characters)
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

struct Received
{
  MessageKind kind = MessageKind::Other;
  std::string typeName, deviceName; // from the header
  double timestamp_s = 0;           // header timestamp (seconds + fraction, as sent)
  double receivedAt_s = 0;          // wallClock_s() when the body was fully read
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero(); // Position (TDATA: its first tool)
  std::vector<TrackedTool> tools; // TDATA (a Position): every tool, in the message's order
  Eigen::Vector3d gradient_mT_per_m = Eigen::Vector3d::Zero(); // Gradient
  std::string text; // STRING body (Command: its XML), STATUS message, Ack: Message
  std::string commandUid, commandName; // Command and Ack: <uid> of CMD_/ACK_, Name attribute
  std::map<std::string, std::string> commandAttributes; // the other attributes (Ack: Status too)
  bool ackSuccess = false;                              // Ack: Status="SUCCESS"
  int statusCode = 0;                                   // STATUS
  std::string statusName;                               // STATUS error name
  std::string error; // Garbled: why; Other: why it was not decoded, when that is not just its type
};

// The clock OpenIGTLink timestamps use: the system clock, seconds since the
// epoch.
double wallClock_s();

class Connection
{
public:
  // Connects to host:port within timeout_s (TCP_NODELAY on). nullptr and
  // *error (when given) on failure.
  static std::unique_ptr<Connection> connect(const std::string& host,
                                             int port,
                                             double timeout_s,
                                             std::string* error);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Each returns true when the whole message was handed to the kernel.
  bool sendPosition(const std::string& device,
                    double timestamp_s,
                    const Eigen::Vector3d& position_mm,
                    bool asTransform = true);
  bool sendGradient(const std::string& device,
                    double timestamp_s,
                    const Eigen::Vector3d& gradient_mT_per_m);
  // code in 0..19 (igtl::StatusMessage::STATUS_*); others are refused.
  bool sendStatus(const std::string& device,
                  double timestamp_s,
                  int code,
                  const std::string& name,
                  const std::string& message);
  bool sendString(const std::string& device, double timestamp_s, const std::string& text);
  // STRING, device CMD_<uid>, body <Command Name="name" k="v" .../>, stamped
  // wallClock_s(). Attribute names must be XML names and not "Name".
  bool sendCommand(const std::string& uid,
                   const std::string& name,
                   const std::map<std::string, std::string>& attributes = {});
  // STRING, device ACK_<uid>, body <CommandReply Name=".." Status="SUCCESS|FAIL" Message=".."/>.
  bool sendAck(const std::string& uid,
               const std::string& commandName,
               bool success,
               const std::string& message);
  // Sends a packed message as is (header + body); for tools and tests.
  bool sendRaw(const void* bytes, std::size_t size);

  // The next message, waiting at most timeout_s (<= 0: only what is already
  // there). nullopt: nothing complete within the timeout (a partly received
  // message is kept for the next call), or the connection is closed / the peer
  // is gone (then open() is false). A stream that is not OpenIGTLink (bad
  // header) is reported once as Garbled and the connection is closed; a peer
  // that leaves mid-message likewise.
  std::optional<Received> receive(double timeout_s);

  bool open() const;
  void close();             // idempotent; safe from any thread; wakes a blocked receive
  std::string peer() const; // "address:port"

  void setSendTimeout(double seconds);
  double sendTimeout_s() const;

  struct Impl;

private:
  explicit Connection(std::unique_ptr<Impl> impl);
  friend class Listener;
  std::unique_ptr<Impl> impl_;
};

class Listener
{
public:
  // Binds host only ("" means 127.0.0.1); port 0: an ephemeral port.
  static std::unique_ptr<Listener> listen(const std::string& host, int port, std::string* error);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  int port() const;
  std::unique_ptr<Connection> accept(double timeout_s); // nullptr on timeout or after close()
  void close(); // idempotent; safe from any thread; wakes a blocked accept

  struct Impl;

private:
  explicit Listener(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Reconnection back-off for a client: next_s() gives first_s, 2 first_s, 4
// first_s ... capped at max_s; the caller sleeps that long between tries.
// first_s is at least 1 ms and max_s at least first_s, so a loop over it never
// spins.
class Backoff
{
public:
  explicit Backoff(double first_s = 0.1, double max_s = 2.0);
  double next_s();
  void reset();

private:
  double first_s_, max_s_, next_;
};

} // namespace mrnav::link
