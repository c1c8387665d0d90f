// The OpenIGTLink v2 link. Messages are packed and unpacked (CRC included) by
// OpenIGTLink 1.11's message classes; the transport is plain POSIX sockets
// (non-blocking, poll with a wake pipe) rather than igtl::ClientSocket /
// igtl::ServerSocket, because in 1.11 those cannot give what the link needs:
// ServerSocket binds INADDR_ANY only (the link binds the host it is given),
// ClientSocket::ConnectToServer has no timeout, Socket::Receive drops a partly
// read message on a receive timeout, and nothing wakes a thread blocked in
// Receive (the descriptor is protected, so shutdown() cannot be called on it).
//
// NDARRAY is packed by the igtl_ndarray C functions in a small MessageBase
// subclass, not by igtl::NDArrayMessage: in 1.11 that class leaks the
// igtl_ndarray_info buffers on every Pack and Unpack and frees new[] memory
// with delete (ASan: alloc-dealloc-mismatch), and Array<T>::SetValue indexes
// out of bounds.

#include "IgtlLink.h"

#include "IgtlLinkInternal.h"
#include "IgtlStreamParser.h"

#include <igtlMessageHeader.h>
#include <igtlPositionMessage.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>
#include <igtl_ndarray.h>
#include <igtl_util.h>

#include <pugixml.hpp>

#include <arpa/inet.h>
#include <cerrno>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <sstream>
#include <vector>

namespace mrnav::link {

namespace {

using Clock = std::chrono::steady_clock;

using detail::initialiseIgtl;
using detail::Vector3NDArrayMessage;

constexpr std::size_t kMaxDeviceName = IGTL_HEADER_NAME_SIZE;
constexpr std::size_t kMaxStatusName = 19; // igtl 1.11 readers need the NUL in the 20 bytes

#ifdef MSG_NOSIGNAL
constexpr int kSendFlags = MSG_NOSIGNAL;
#else
constexpr int kSendFlags = 0; // SO_NOSIGPIPE is set on the socket instead
#endif

std::string errnoText(int err)
{
  char buf[256];
  buf[0] = '\0';
  // GNU strerror_r returns the message pointer; XSI fills buf.
#if defined(__GLIBC__) && defined(_GNU_SOURCE)
  return strerror_r(err, buf, sizeof buf);
#else
  strerror_r(err, buf, sizeof buf);
  return buf;
#endif
}

void setError(std::string* error, const std::string& text)
{
  if (error)
    *error = text;
}

int remainingMs(Clock::time_point deadline)
{
  auto left =
    std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
  if (left <= 0)
    return 0;
  long long ms = (left + 999) / 1000;
  return int(std::min<long long>(ms, INT_MAX / 2));
}

Clock::time_point deadlineAfter(double seconds)
{
  if (!(seconds > 0)) // also NaN
    return Clock::now();
  seconds = std::min(seconds, 1e7); // ~4 months: no overflow of the duration
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

void configureSocket(int fd)
{
  int on = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
#ifdef SO_NOSIGPIPE
  setsockopt(fd, SOL_SOCKET, SO_NOSIGPIPE, &on, sizeof on);
#endif
}

bool setNonBlockingCloexec(int fd)
{
  int flags = fcntl(fd, F_GETFL, 0);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0)
    return false;
  int fdflags = fcntl(fd, F_GETFD, 0);
  return fdflags >= 0 && fcntl(fd, F_SETFD, fdflags | FD_CLOEXEC) >= 0;
}

int openSocket(int family)
{
  int fd = ::socket(family, SOCK_STREAM, 0);
  if (fd < 0)
    return -1;
  if (!setNonBlockingCloexec(fd)) {
    ::close(fd);
    return -1;
  }
  return fd;
}

struct WakePipe
{
  int rd = -1, wr = -1;
  bool create()
  {
    int fds[2];
    if (::pipe(fds) != 0)
      return false;
    rd = fds[0];
    wr = fds[1];
    return setNonBlockingCloexec(rd) && setNonBlockingCloexec(wr);
  }
  void wake()
  {
    const char c = 1;
    if (wr >= 0) {
      ssize_t r = ::write(wr, &c, 1); // full pipe: already woken
      (void)r;
    }
  }
  ~WakePipe()
  {
    if (rd >= 0)
      ::close(rd);
    if (wr >= 0)
      ::close(wr);
  }
};

std::string formatAddress(const sockaddr* sa)
{
  char host[INET6_ADDRSTRLEN] = "?";
  int port = 0;
  if (sa->sa_family == AF_INET) {
    auto* in = reinterpret_cast<const sockaddr_in*>(sa);
    inet_ntop(AF_INET, &in->sin_addr, host, sizeof host);
    port = ntohs(in->sin_port);
    return std::string(host) + ":" + std::to_string(port);
  }
  if (sa->sa_family == AF_INET6) {
    auto* in6 = reinterpret_cast<const sockaddr_in6*>(sa);
    inet_ntop(AF_INET6, &in6->sin6_addr, host, sizeof host);
    port = ntohs(in6->sin6_port);
    return "[" + std::string(host) + "]:" + std::to_string(port);
  }
  return "?";
}

std::string peerName(int fd)
{
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&ss), &len) != 0)
    return "?";
  return formatAddress(reinterpret_cast<sockaddr*>(&ss));
}

// Seconds + 2^-32 fractions, the header's 64-bit timestamp.
void splitTimestamp(double t, unsigned int* sec, unsigned int* frac)
{
  if (!std::isfinite(t) || t <= 0) {
    *sec = 0;
    *frac = 0;
    return;
  }
  if (t >= 4294967296.0) {
    *sec = 0xFFFFFFFFu;
    *frac = 0xFFFFFFFFu;
    return;
  }
  double whole = std::floor(t);
  std::uint64_t s = std::uint64_t(whole);
  std::uint64_t fr = std::uint64_t(std::llround((t - whole) * 4294967296.0));
  if (fr >= (std::uint64_t(1) << 32)) {
    fr = 0;
    ++s;
  }
  if (s > 0xFFFFFFFFu) {
    s = 0xFFFFFFFFu;
    fr = 0xFFFFFFFFu;
  }
  *sec = unsigned(s);
  *frac = unsigned(fr);
}

bool isXmlName(const std::string& s)
{
  if (s.empty())
    return false;
  auto first = [](unsigned char c) { return std::isalpha(c) || c == '_' || c == ':'; };
  if (!first(s[0]))
    return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == ':' || c == '-' || c == '.'))
      return false;
  return true;
}

bool validXmlText(const std::string& s)
{
  for (unsigned char c : s)
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
      return false; // not representable in XML 1.0, even escaped
  return true;
}

struct StringWriter : pugi::xml_writer
{
  std::string out;
  void write(const void* data, size_t size) override
  {
    out.append(static_cast<const char*>(data), size);
  }
};

// <element a="v" .../>, values escaped; empty on an invalid name or value.
std::string writeElement(const char* element,
                         const std::vector<std::pair<std::string, std::string>>& attributes)
{
  pugi::xml_document doc;
  pugi::xml_node node = doc.append_child(element);
  for (const auto& [key, value] : attributes) {
    if (!isXmlName(key) || !validXmlText(value) || node.attribute(key.c_str()))
      return {};
    node.append_attribute(key.c_str()).set_value(value.c_str());
  }
  StringWriter writer;
  doc.save(writer, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
  return writer.out;
}

bool validDevice(const std::string& device)
{
  return device.size() <= kMaxDeviceName && device.find('\0') == std::string::npos;
}

} // namespace

const char* toString(MessageKind kind)
{
  switch (kind) {
    case MessageKind::Position:
      return "Position";
    case MessageKind::Command:
      return "Command";
    case MessageKind::Gradient:
      return "Gradient";
    case MessageKind::Status:
      return "Status";
    case MessageKind::String:
      return "String";
    case MessageKind::Other:
      return "Other";
    case MessageKind::Garbled:
      return "Garbled";
    case MessageKind::Ack:
      return "Ack";
  }
  return "?";
}

double wallClock_s()
{
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

// ---------------------------------------------------------------- Connection

struct Connection::Impl
{
  int fd = -1;
  WakePipe wake;
  std::string peer;
  std::atomic<bool> closed{ false };   // close() was called, or the stream is unusable
  std::atomic<bool> shutDown{ false }; // shutdown() was called on fd
  std::atomic<bool> peerGone{ false }; // EOF or a socket error
  std::atomic<double> sendTimeout{ 1.0 };

  std::mutex txMutex;

  // Receive state (under rxMutex).
  std::mutex rxMutex;
  StreamParser parser;

  ~Impl()
  {
    if (fd >= 0)
      ::close(fd);
  }

  bool isOpen() const { return !closed.load() && !peerGone.load(); }

  // Idempotent, from any thread: fd itself stays valid until ~Impl, so a
  // thread blocked on it wakes up instead of using a recycled descriptor.
  void shutdownNow()
  {
    closed = true;
    if (!shutDown.exchange(true)) {
      if (fd >= 0)
        ::shutdown(fd, SHUT_RDWR);
      wake.wake();
    }
  }

  // A complete message from the bytes received, if there is one.
  std::optional<Received> parse()
  {
    std::optional<Received> r = parser.next();
    if (r) {
      r->receivedAt_s = wallClock_s();
      if (parser.broken())
        shutdownNow(); // not OpenIGTLink: no way to find the next message
    }
    return r;
  }

  std::optional<Received> receive(double timeout_s)
  {
    std::lock_guard<std::mutex> lock(rxMutex);
    const Clock::time_point deadline = deadlineAfter(timeout_s);
    std::uint8_t chunk[65536];
    for (bool first = true;; first = false) {
      if (closed)
        return std::nullopt;
      if (auto r = parse())
        return r;
      if (peerGone)
        return std::nullopt;
      int wait = remainingMs(deadline);
      if (wait == 0 && !first)
        return std::nullopt;
      pollfd fds[2] = { { fd, POLLIN, 0 }, { wake.rd, POLLIN, 0 } };
      int n = ::poll(fds, 2, wait);
      if (n < 0) {
        if (errno == EINTR)
          continue;
        peerGone = true;
        return std::nullopt;
      }
      if (closed || (fds[1].revents & POLLIN))
        return std::nullopt;
      if (n == 0) {
        if (wait == 0)
          return std::nullopt;
        continue; // the deadline is checked above
      }
      ssize_t got = ::recv(fd, chunk, sizeof chunk, 0);
      if (got > 0) {
        parser.feed(chunk, std::size_t(got));
        continue;
      }
      if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
        continue;
      // EOF or a socket error: the peer is gone.
      const int err = got < 0 ? errno : 0;
      peerGone = true;
      if (closed)
        return std::nullopt;
      if (auto r = parse())
        return r; // a last complete message
      if (parser.midMessage()) {
        Received r = parser.interrupted(std::string("connection ") +
                                        (err ? "failed (" + errnoText(err) + ")" : "closed") +
                                        " in the middle of a message");
        r.receivedAt_s = wallClock_s();
        return r;
      }
      return std::nullopt;
    }
  }

  bool send(const void* bytes, std::size_t size)
  {
    std::lock_guard<std::mutex> lock(txMutex);
    if (!isOpen())
      return false;
    const auto* p = static_cast<const std::uint8_t*>(bytes);
    std::size_t sent = 0;
    const Clock::time_point deadline = deadlineAfter(sendTimeout.load());
    while (sent < size) {
      ssize_t n = ::send(fd, p + sent, size - sent, kSendFlags);
      if (n > 0) {
        sent += std::size_t(n);
        continue;
      }
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        int wait = remainingMs(deadline);
        pollfd fds[2] = { { fd, POLLOUT, 0 }, { wake.rd, POLLIN, 0 } };
        int r = wait > 0 ? ::poll(fds, 2, wait) : 0;
        if (r < 0 && errno == EINTR)
          continue;
        if (r > 0 && !closed && !(fds[1].revents & POLLIN))
          continue;
        // Timed out or closed. Part of a message on the wire would
        // desynchronise the stream: close it.
        if (sent > 0)
          shutdownNow();
        return false;
      }
      peerGone = true; // EPIPE, ECONNRESET, ...
      return false;
    }
    return true;
  }

  bool sendMessage(igtl::MessageBase* m)
  {
    if (!m->Pack())
      return false;
    return send(m->GetPackPointer(), std::size_t(m->GetPackSize()));
  }
};

Connection::Connection(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Connection::~Connection()
{
  close();
}

std::unique_ptr<Connection> Connection::connect(const std::string& host,
                                                int port,
                                                double timeout_s,
                                                std::string* error)
{
  try {
    initialiseIgtl();
    const std::string target = (host.empty() ? "127.0.0.1" : host) + ":" + std::to_string(port);
    if (port <= 0 || port > 65535) {
      setError(error, "connect " + target + ": bad port");
      return nullptr;
    }
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_NUMERICSERV;
    addrinfo* list = nullptr;
    const std::string service = std::to_string(port);
    int rc = getaddrinfo(host.empty() ? "127.0.0.1" : host.c_str(), service.c_str(), &hints, &list);
    if (rc != 0) {
      setError(error, "connect " + target + ": " + gai_strerror(rc));
      return nullptr;
    }
    const Clock::time_point deadline = deadlineAfter(timeout_s);
    std::string last = "no address";
    for (addrinfo* a = list; a; a = a->ai_next) {
      int fd = openSocket(a->ai_family);
      if (fd < 0) {
        last = errnoText(errno);
        continue;
      }
      int r = ::connect(fd, a->ai_addr, a->ai_addrlen);
      int err = r == 0 ? 0 : errno;
      if (r != 0 && (err == EINPROGRESS || err == EINTR)) {
        for (;;) {
          pollfd p{ fd, POLLOUT, 0 };
          int n = ::poll(&p, 1, remainingMs(deadline));
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0) {
            err = n == 0 ? ETIMEDOUT : errno;
            break;
          }
          socklen_t len = sizeof err;
          if (getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0)
            err = errno;
          break;
        }
      }
      if (err == 0) {
        freeaddrinfo(list);
        configureSocket(fd);
        auto impl = std::make_unique<Impl>();
        impl->fd = fd;
        impl->peer = peerName(fd);
        if (!impl->wake.create()) {
          setError(error, "connect " + target + ": pipe: " + errnoText(errno));
          return nullptr;
        }
        return std::unique_ptr<Connection>(new Connection(std::move(impl)));
      }
      ::close(fd);
      if (err == ETIMEDOUT) {
        std::ostringstream os;
        os << "timed out after " << std::max(timeout_s, 0.0) << " s";
        last = os.str();
      } else {
        last = errnoText(err);
      }
      if (remainingMs(deadline) == 0)
        break;
    }
    freeaddrinfo(list);
    setError(error, "connect " + target + ": " + last);
    return nullptr;
  } catch (const std::exception& e) {
    setError(error, std::string("connect: ") + e.what());
  } catch (...) {
    setError(error, "connect: unknown failure");
  }
  return nullptr;
}

namespace {
template<class M>
typename M::Pointer newMessage(const std::string& device, double timestamp_s)
{
  typename M::Pointer m = M::New();
  m->SetDeviceName(device.c_str());
  unsigned int sec, frac;
  splitTimestamp(timestamp_s, &sec, &frac);
  m->SetTimeStamp(sec, frac);
  return m;
}
} // namespace

bool Connection::sendPosition(const std::string& device,
                              double timestamp_s,
                              const Eigen::Vector3d& position_mm,
                              bool asTransform)
{
  try {
    if (!validDevice(device) || !position_mm.allFinite())
      return false;
    if (asTransform) {
      auto m = newMessage<igtl::TransformMessage>(device, timestamp_s);
      igtl::Matrix4x4 matrix;
      igtl::IdentityMatrix(matrix);
      for (int i = 0; i < 3; ++i)
        matrix[i][3] = float(position_mm[i]);
      m->SetMatrix(matrix);
      return impl_->sendMessage(m);
    }
    auto m = newMessage<igtl::PositionMessage>(device, timestamp_s);
    m->SetPackType(igtl::PositionMessage::ALL);
    m->SetPosition(float(position_mm.x()), float(position_mm.y()), float(position_mm.z()));
    m->SetQuaternion(0.0f, 0.0f, 0.0f, 1.0f);
    return impl_->sendMessage(m);
  } catch (...) {
    return false;
  }
}

bool Connection::sendGradient(const std::string& device,
                              double timestamp_s,
                              const Eigen::Vector3d& gradient_mT_per_m)
{
  try {
    if (!validDevice(device) || !gradient_mT_per_m.allFinite())
      return false;
    auto m = newMessage<Vector3NDArrayMessage>(device, timestamp_s);
    m->setValues(gradient_mT_per_m);
    return impl_->sendMessage(m);
  } catch (...) {
    return false;
  }
}

bool Connection::sendStatus(const std::string& device,
                            double timestamp_s,
                            int code,
                            const std::string& name,
                            const std::string& message)
{
  try {
    if (!validDevice(device) || code < 0 || code >= igtl::StatusMessage::STATUS_NUM_TYPES ||
        name.size() > kMaxStatusName || name.find('\0') != std::string::npos ||
        message.find('\0') != std::string::npos)
      return false;
    auto m = newMessage<igtl::StatusMessage>(device, timestamp_s);
    m->SetCode(code);
    m->SetSubCode(0);
    m->SetErrorName(name.c_str());
    m->SetStatusString(message.c_str());
    return impl_->sendMessage(m);
  } catch (...) {
    return false;
  }
}

bool Connection::sendString(const std::string& device, double timestamp_s, const std::string& text)
{
  try {
    if (!validDevice(device) || text.size() > 0xFFFF)
      return false;
    auto m = newMessage<igtl::StringMessage>(device, timestamp_s);
    std::string copy = text;
    if (text.size() > 0 && m->SetString(copy) == 0)
      return false;
    const bool ascii =
      std::all_of(text.begin(), text.end(), [](char c) { return (unsigned char)c < 0x80; });
    m->SetEncoding(ascii ? 3 : 106); // IANA MIBenum: US-ASCII, UTF-8
    return impl_->sendMessage(m);
  } catch (...) {
    return false;
  }
}

bool Connection::sendCommand(const std::string& uid,
                             const std::string& name,
                             const std::map<std::string, std::string>& attributes)
{
  try {
    if (uid.empty() || name.empty() || attributes.count("Name"))
      return false;
    std::vector<std::pair<std::string, std::string>> all{ { "Name", name } };
    all.insert(all.end(), attributes.begin(), attributes.end());
    std::string xml = writeElement("Command", all);
    return !xml.empty() && sendString("CMD_" + uid, wallClock_s(), xml);
  } catch (...) {
    return false;
  }
}

bool Connection::sendAck(const std::string& uid,
                         const std::string& commandName,
                         bool success,
                         const std::string& message)
{
  try {
    if (uid.empty())
      return false;
    std::string xml = writeElement("CommandReply",
                                   { { "Name", commandName },
                                     { "Status", success ? "SUCCESS" : "FAIL" },
                                     { "Message", message } });
    return !xml.empty() && sendString("ACK_" + uid, wallClock_s(), xml);
  } catch (...) {
    return false;
  }
}

bool Connection::sendRaw(const void* bytes, std::size_t size)
{
  try {
    return impl_->send(bytes, size);
  } catch (...) {
    return false;
  }
}

std::optional<Received> Connection::receive(double timeout_s)
{
  try {
    return impl_->receive(timeout_s);
  } catch (...) {
    // bad_alloc: the stream position is unknown now.
    impl_->shutdownNow();
    return std::nullopt;
  }
}

bool Connection::open() const
{
  return impl_->isOpen();
}

void Connection::close()
{
  if (impl_)
    impl_->shutdownNow();
}

std::string Connection::peer() const
{
  return impl_->peer;
}

void Connection::setSendTimeout(double seconds)
{
  impl_->sendTimeout = seconds > 0 ? seconds : 0.0;
}

double Connection::sendTimeout_s() const
{
  return impl_->sendTimeout.load();
}

// ------------------------------------------------------------------ Listener

struct Listener::Impl
{
  int fd = -1;
  int port = 0;
  WakePipe wake;
  std::atomic<bool> closed{ false };
  std::mutex acceptMutex;

  ~Impl()
  {
    if (fd >= 0)
      ::close(fd);
  }
};

Listener::Listener(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Listener::~Listener()
{
  close();
}

std::unique_ptr<Listener> Listener::listen(const std::string& host, int port, std::string* error)
{
  try {
    initialiseIgtl();
    const std::string bindHost = host.empty() ? "127.0.0.1" : host;
    const std::string target = bindHost + ":" + std::to_string(port);
    if (port < 0 || port > 65535) {
      setError(error, "listen " + target + ": bad port");
      return nullptr;
    }
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    addrinfo* list = nullptr;
    const std::string service = std::to_string(port);
    int rc = getaddrinfo(bindHost.c_str(), service.c_str(), &hints, &list);
    if (rc != 0) {
      setError(error, "listen " + target + ": " + gai_strerror(rc));
      return nullptr;
    }
    std::string last = "no address";
    for (addrinfo* a = list; a; a = a->ai_next) {
      int fd = openSocket(a->ai_family);
      if (fd < 0) {
        last = errnoText(errno);
        continue;
      }
      int on = 1;
      setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
      if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, 8) != 0) {
        last = errnoText(errno);
        ::close(fd);
        continue;
      }
      freeaddrinfo(list);
      auto impl = std::make_unique<Impl>();
      impl->fd = fd;
      sockaddr_storage ss{};
      socklen_t len = sizeof ss;
      if (getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len) == 0)
        impl->port = ss.ss_family == AF_INET6
                       ? ntohs(reinterpret_cast<sockaddr_in6*>(&ss)->sin6_port)
                       : ntohs(reinterpret_cast<sockaddr_in*>(&ss)->sin_port);
      if (!impl->wake.create()) {
        setError(error, "listen " + target + ": pipe: " + errnoText(errno));
        return nullptr;
      }
      return std::unique_ptr<Listener>(new Listener(std::move(impl)));
    }
    freeaddrinfo(list);
    setError(error, "listen " + target + ": " + last);
  } catch (const std::exception& e) {
    setError(error, std::string("listen: ") + e.what());
  } catch (...) {
    setError(error, "listen: unknown failure");
  }
  return nullptr;
}

int Listener::port() const
{
  return impl_->port;
}

std::unique_ptr<Connection> Listener::accept(double timeout_s)
{
  try {
    std::lock_guard<std::mutex> lock(impl_->acceptMutex);
    const Clock::time_point deadline = deadlineAfter(timeout_s);
    for (bool first = true;; first = false) {
      if (impl_->closed)
        return nullptr;
      int wait = remainingMs(deadline);
      if (wait == 0 && !first)
        return nullptr;
      pollfd fds[2] = { { impl_->fd, POLLIN, 0 }, { impl_->wake.rd, POLLIN, 0 } };
      int n = ::poll(fds, 2, wait);
      if (n < 0 && errno != EINTR)
        return nullptr;
      if (impl_->closed || (fds[1].revents & POLLIN))
        return nullptr;
      if (n <= 0) {
        if (wait == 0)
          return nullptr;
        continue;
      }
      int fd = ::accept(impl_->fd, nullptr, nullptr);
      if (fd < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNABORTED)
          continue;     // the peer left already, or a signal
        return nullptr; // EMFILE and the like: retrying at once would spin
      }
      if (!setNonBlockingCloexec(fd)) {
        ::close(fd);
        continue;
      }
      configureSocket(fd);
      auto impl = std::make_unique<Connection::Impl>();
      impl->fd = fd;
      impl->peer = peerName(fd);
      if (!impl->wake.create())
        return nullptr;
      return std::unique_ptr<Connection>(new Connection(std::move(impl)));
    }
  } catch (...) {
    return nullptr;
  }
}

void Listener::close()
{
  if (impl_ && !impl_->closed.exchange(true)) {
    ::shutdown(impl_->fd, SHUT_RDWR);
    impl_->wake.wake();
  }
}

// ------------------------------------------------------------------- Backoff

Backoff::Backoff(double first_s, double max_s)
  : first_s_(std::isfinite(first_s) ? std::max(first_s, 1e-3) : 0.1),
    max_s_(std::isfinite(max_s) ? std::max(max_s, first_s_) : std::max(2.0, first_s_)),
    next_(first_s_)
{
}

double Backoff::next_s()
{
  double d = next_;
  next_ = std::min(next_ * 2.0, max_s_);
  return d;
}

void Backoff::reset()
{
  next_ = first_s_;
}

} // namespace mrnav::link
