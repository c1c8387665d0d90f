#include "RealtimeNavigator.h"

#include "Controller.h"
#include "FixtureMonitor.h"
#include "RunText.h"
#include "SafetyVerdict.h"
#include "ScannerSafety.h"
#include "SimulatedLoop.h"
#include "SpscQueue.h"
#include "Tracker.h"
#include "WaveformGenerator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <mutex>
#include <optional>
#include <pthread.h>
#include <sched.h>
#include <stdexcept>
#include <thread>

namespace mrnav {

namespace {

using text::millimetres;
using text::seconds;

// The control thread's receive returns at least this often, so that a stop
// decided on another thread while no position comes (tracking lost, the
// operator's Ctrl-C) reaches the command stream within it.
constexpr double kReceiveTimeout_s = 5e-3;
// A sleeping thread (the monitor, the observer) looks again at least this
// often: a wake-up it missed costs no more than this.
constexpr double kMaxSleep_s = 5e-3;

struct ObservedItem
{
  double time_s = 0.0;
  double measuredAt_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero();
};

struct MonitorItem
{
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double setpointAbscissa_m = 0.0;
  SpeedSetpoint setpointSpeed;
  double waiting_s = 0.0;
  long sequence = 0;
};

// printf into a string of whatever length the text takes.
std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string formatted(const char* format, ...)
{
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text(n > 0 ? std::size_t(n) : 0, '\0');
  if (n > 0)
    std::vsnprintf(text.data(), text.size() + 1, format, again);
  va_end(again);
  return text;
}

// Why a run stopped, as the control thread records it: a
// code and its numbers (no allocation); text() makes the message, whole, on
// the threads that report.
enum class StopCause
{
  Text,          // text is the message
  RecordFull,    // the record of updates is full
  RefusedStart,  // values: x, y, z, distance from the start, corridor radius [mm]
  OperatorAbort, // text: the command's uid
  Interlock,     // values: the command's largest |G|, G_max [mT/m] (NaN: not finite)
  LinkDropped,   // text: the link's detail (may be empty)
  SendFailed     // a gradient's write failed
};

struct StopNote
{
  StopCause cause = StopCause::Text;
  double values[5] = {};
  std::string text;

  std::string message() const
  {
    switch (cause) {
      case StopCause::Text:
        return text;
      case StopCause::RecordFull:
        return "the record is full: the time limit passed";
      case StopCause::RefusedStart:
        return formatted("refused to start: the sphere is tracked at (%.1f, %.1f, %.1f) mm, "
                         "%.1f mm from the path's start (corridor radius %.1f mm); it must "
                         "start in the corridor at the path's start",
                         values[0],
                         values[1],
                         values[2],
                         values[3],
                         values[4]);
      case StopCause::OperatorAbort:
        return "the operator aborted (command " + text + ")";
      case StopCause::Interlock:
        return formatted("the interlock refused a command of %.2f mT/m (G_max %.2f mT/m): it "
                         "was not sent",
                         values[0],
                         values[1]);
      case StopCause::LinkDropped:
        return "the scanner link dropped" + (text.empty() ? std::string() : ": " + text);
      case StopCause::SendFailed:
        return "the scanner link dropped (a send failed)";
    }
    return text;
  }
};

// The acknowledgement as the control thread records it (no allocation):
// the monitor thread makes its text and sends it.
enum class AckText
{
  Started,
  Paused,
  Resumed,
  Aborting,
  TargetNeedsPosition,
  TargetAt // value: the target's abscissa [mm]
};

struct AckItem
{
  OperatorCommand command;
  bool success = true;
  AckText text = AckText::Started;
  double value = 0.0;

  std::string message() const
  {
    switch (text) {
      case AckText::Started:
        return "started";
      case AckText::Paused:
        return "paused: the setpoint holds";
      case AckText::Resumed:
        return "resumed";
      case AckText::Aborting:
        return "aborting: ramping the gradients to zero";
      case AckText::TargetNeedsPosition:
        return "SetTarget needs a Position=\"x,y,z\" attribute (mm)";
      case AckText::TargetAt:
        return formatted("target at s = %.2f mm", value);
    }
    return {};
  }
};

LatencySummary summarise(std::vector<double> values_us)
{
  LatencySummary summary;
  summary.count = static_cast<long>(values_us.size());
  if (values_us.empty())
    return summary;
  std::sort(values_us.begin(), values_us.end());
  const auto at = [&](double q) {
    const std::size_t i =
      std::min(values_us.size() - 1, static_cast<std::size_t>(std::ceil(q * values_us.size()) - 1));
    return values_us[i];
  };
  summary.median_us = at(0.5);
  summary.p99_us = at(0.99);
  summary.max_us = values_us.back();
  return summary;
}

// The latency and its stages over the samples: the control latency over the
// written commands (latency_us > 0), the others over every update.
void summariseStages(RealtimeReport* report)
{
  std::vector<double> latency, linkIn, compute, waveform, linkOut, ages;
  for (const RealtimeSample& s : report->samples) {
    if (s.latency_us > 0.0) {
      latency.push_back(s.latency_us);
      waveform.push_back(s.waveform_ns * 1e-3);
      linkOut.push_back(s.linkOut_us);
    }
    linkIn.push_back(s.linkIn_us);
    compute.push_back(s.compute_ns * 1e-3);
    ages.push_back(s.age_us);
  }
  report->controlLatency = summarise(std::move(latency));
  report->linkInTime = summarise(std::move(linkIn));
  report->computeTime = summarise(std::move(compute));
  report->waveformTime = summarise(std::move(waveform));
  report->linkOutTime = summarise(std::move(linkOut));
  report->trackingAge = summarise(std::move(ages));
}

// Everything the three threads share: the control thread (the critical path),
// the monitor and the observer.
class Session
{
public:
  Session(const NavigationModel& model,
          ScannerLink& link,
          const RealtimeOptions& options,
          const std::atomic<bool>* interrupt)
    : model_(model), link_(link), options_(options), interrupt_(interrupt),
      tracker_(trackerConfig(model)), controller_(model),
      waveform_(model.parameters(), model.stepsPerUpdate()), monitor_(model), tracked_(64),
      acks_(16), observed_(256)
  {
    const ModelParameters& p = model.parameters();
    samplePeriod_s_ = p.timing.samplePeriod_s;
    updatePeriod_s_ = p.timing.gradientUpdatePeriod_s;
    staleAfter_s_ = options.staleAfter_s > 0.0 ? options.staleAfter_s : samplePeriod_s_;
    const std::size_t capacity =
      static_cast<std::size_t>(model.options().timeLimit_s / samplePeriod_s_) + 64;
    samples_.resize(capacity);
    target_m_.store(model.path().length_m());
    start_m_ = model.path().position(0.0);
    startRadius_m_ = model.corridorRadius_m(0.0);
    // Room for any text a stop records on the control thread (a command's
    // uid: at most 16 characters over OpenIGTLink; the link's reason for a
    // drop), so that it never allocates.
    stopNote_.text.reserve(256);
    abortUid_.reserve(256);
  }

  RealtimeReport run();

private:
  double now() const { return link_.now_s(); }
  bool stopped() const { return stopReason_.load(std::memory_order_acquire) >= 0; }
  // Any thread; the first stop wins. With a cause other than Text and a
  // text within the reserved room it does not allocate, so the control
  // thread may call it.
  void requestStop(TerminationReason reason,
                   StopCause cause,
                   std::initializer_list<double> values = {},
                   const std::string& text = std::string());
  void requestStop(TerminationReason reason, const std::string& message)
  {
    requestStop(reason, StopCause::Text, {}, message);
  }
  // The stop's message, whole (any thread but the control thread: it allocates).
  std::string stopMessage()
  {
    std::lock_guard<std::mutex> lock(stopMutex_);
    return stopNote_.message();
  }
  // The monitor and the observer sleep until ready(), a stop (with
  // untilStop), a wake-up or at most timeout_s; the control thread never
  // waits for them.
  template<class Ready>
  void sleepUntil(Ready ready, bool untilStop, double timeout_s);
  void wakeAll() { wake_.notify_all(); }

  void controlThread();
  // The critical path of one position: false ends the loop (a stop).
  bool onPosition(const TrackedPosition& received, double handed_s);
  void handleOperator(OperatorCommand&& command);
  void rampDown();
  void monitorThread();
  void judge(const MonitorItem& item);
  void sendAcks();
  void observerThread();
  bool sendStatus(bool error, const std::string& state, const std::string& message)
  {
    if (!link_.sendStatus(now(), error, state, message))
      return false;
    messagesOut_.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  const NavigationModel& model_;
  ScannerLink& link_;
  const RealtimeOptions& options_;
  const std::atomic<bool>* interrupt_;
  double samplePeriod_s_ = 0.1;
  double updatePeriod_s_ = 0.1;
  double staleAfter_s_ = 0.1;

  // Owned by the control thread (read by run() after the join).
  Tracker tracker_;
  Controller controller_;
  WaveformGenerator waveform_;
  bool paused_ = false;
  double startTime_s_ = 0.0; // measurement time of the first position used
  double lastSent_s_ = -1e300;
  long sequence_ = 0;
  // Preallocated: the control thread never allocates. Each field of a sample
  // has one writer: the control thread all but abscissa_m and deviation_m,
  // which the monitor adds once it has the sample's copy.
  std::vector<RealtimeSample> samples_;
  Eigen::Vector3d start_m_ = Eigen::Vector3d::Zero(); // the path's start
  double startRadius_m_ = 0.0;                        // the corridor's radius there
  std::string abortUid_;                              // reserved: the Abort's uid
  long messagesIn_ = 0, stale_ = 0, garbled_ = 0, overruns_ = 0;
  long withoutTimestamp_ = 0, futureTimestamps_ = 0;
  double maxClockLead_s_ = 0.0;
  long deadlineMisses_ = 0;
  long monitorBehind_ = 0;
  Eigen::Vector3d finalGradient_T_per_m_ = Eigen::Vector3d::Zero();
  bool zeroDelivered_ = false;
  double rampDown_ms_ = 0.0;
  int schedulingError_ = 0; // pthread_setschedparam's result for the control thread

  // Owned by the monitor thread.
  FixtureMonitor monitor_;
  double monitorHint_m_ = 0.0;

  // Copies off the critical path (the control thread pushes, never waits).
  SpscQueue<MonitorItem> tracked_;   // control → monitor
  SpscQueue<AckItem> acks_;          // control → monitor (which sends them)
  SpscQueue<ObservedItem> observed_; // control → observer

  std::atomic<double> target_m_{ 0.0 }; // abscissa where the run ends
  std::atomic<bool> started_{ false };
  std::atomic<double> startWall_s_{ 0.0 };
  std::atomic<double> lastPosition_s_{ 0.0 }; // arrival of the last good position
  std::atomic<long> judged_{ 0 };             // samples the monitor has judged
  std::atomic<bool> stopClaimed_{ false };
  std::atomic<int> stopReason_{ -1 };
  std::atomic<double> stopDetected_s_{ 0.0 };
  // The control thread's end: the zero sent (or given up on), and how.
  std::atomic<bool> controlDone_{ false };
  std::atomic<bool> linkDown_{ false };    // the link dropped: nothing more goes on it
  std::atomic<bool> reconnected_{ false }; // ...but the zero went out on a new one
  std::atomic<bool> monitorDone_{ false };
  std::atomic<long> messagesOut_{ 0 };
  std::atomic<long> observerDrops_{ 0 };
  std::mutex stopMutex_;
  StopNote stopNote_;
  std::mutex wakeMutex_;
  std::condition_variable wake_;
};

void Session::requestStop(TerminationReason reason,
                          StopCause cause,
                          std::initializer_list<double> values,
                          const std::string& text)
{
  // The first stop wins; its time and note are in place before the reason
  // is published, so whoever sees the reason sees them too.
  if (!stopClaimed_.exchange(true, std::memory_order_acq_rel)) {
    stopDetected_s_.store(now(), std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(stopMutex_);
      stopNote_.cause = cause;
      std::size_t i = 0;
      for (double v : values)
        if (i < std::size(stopNote_.values))
          stopNote_.values[i++] = v;
      stopNote_.text.assign(text);
    }
    stopReason_.store(static_cast<int>(reason), std::memory_order_release);
  }
  wakeAll();
}

template<class Ready>
void Session::sleepUntil(Ready ready, bool untilStop, double timeout_s)
{
  const double until = now() + timeout_s;
  for (;;) {
    if (ready() || (untilStop && stopped()))
      return;
    const double t = now();
    if (t >= until)
      return;
    // Notifications come without the mutex (the control thread never takes
    // it), so one may be lost: the bounded sleep makes up for it.
    std::unique_lock<std::mutex> lock(wakeMutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(std::clamp(until - t, 20e-6, kMaxSleep_s)));
  }
}

void Session::controlThread()
{
  schedulingError_ = requestRealtimePriority(options_.controlPriority);
  while (!stopped()) {
    std::optional<LinkEvent> event = link_.receive(kReceiveTimeout_s);
    if (!event)
      continue;
    const double handed = now();
    switch (event->kind) {
      case LinkEvent::Kind::Position:
        ++messagesIn_;
        if (!onPosition(event->position, handed))
          return rampDown();
        continue;
      case LinkEvent::Kind::Command:
        ++messagesIn_;
        handleOperator(std::move(event->command));
        continue;
      case LinkEvent::Kind::Garbled:
        ++garbled_;
        continue;
      case LinkEvent::Kind::Disconnected:
        linkDown_.store(true, std::memory_order_relaxed);
        requestStop(TerminationReason::Disconnect, StopCause::LinkDropped, {}, event->detail);
        continue;
    }
  }
  rampDown();
}

bool Session::onPosition(const TrackedPosition& received, double handed_s)
{
  TrackedPosition position = received;
  if (!position.hasTimestamp) {
    // OpenIGTLink: timestamp 0 is "not measured". The receive time is the
    // best the navigator knows; nothing to call stale.
    ++withoutTimestamp_;
    position.measuredAt_s = position.receivedAt_s;
  } else if (position.measuredAt_s > position.receivedAt_s) {
    // Measured after it arrived: the sender's clock runs ahead of this one.
    // Its age is unknown, so the receive time stands in, counted.
    ++futureTimestamps_;
    maxClockLead_s_ = std::max(maxClockLead_s_, position.measuredAt_s - position.receivedAt_s);
    position.measuredAt_s = position.receivedAt_s;
  } else if (position.receivedAt_s - position.measuredAt_s > staleAfter_s_) {
    ++stale_;
    return true;
  }
  if (!position.position_m.allFinite()) {
    ++garbled_;
    return true;
  }
  lastPosition_s_.store(position.receivedAt_s, std::memory_order_relaxed);
  if (!started_.load(std::memory_order_relaxed)) {
    if (!options_.autoStart)
      return true;
    started_.store(true);
  }
  if (sequence_ == 0) {
    // The first position must be where the plan starts: in the corridor at
    // the path's start. Otherwise nothing but zero is ever commanded.
    const double d = (position.position_m - start_m_).norm();
    if (!(d <= startRadius_m_)) {
      const Eigen::Vector3d& x = position.position_m;
      requestStop(TerminationReason::RefusedStart,
                  StopCause::RefusedStart,
                  { x.x() * 1e3, x.y() * 1e3, x.z() * 1e3, d * 1e3, startRadius_m_ * 1e3 });
      return false;
    }
    startTime_s_ = position.measuredAt_s;
    startWall_s_.store(position.receivedAt_s);
    tracker_.reset(Eigen::Vector3d::Zero());
    controller_.reset();
  }
  if (sequence_ >= static_cast<long>(samples_.size())) {
    requestStop(TerminationReason::TimeLimit, StopCause::RecordFull);
    return false;
  }
  // The monitor had a whole T_p for the previous update's copy; if it has
  // not judged it yet, its stop could come an update late (counted).
  if (judged_.load(std::memory_order_acquire) < sequence_)
    ++monitorBehind_;

  // Tracker, setpoint and controller.
  const auto begin = std::chrono::steady_clock::now();
  const double t = position.measuredAt_s - startTime_s_;
  const TrackedState tracked =
    tracker_.update(t, position.position_m, controller_.expectedMotion());
  // The command is played from now for one update period; the sample's
  // time is its measurement's, so its age is already in start − t.
  CommandHold hold;
  hold.start_s = position.receivedAt_s - startTime_s_;
  hold.duration_s = updatePeriod_s_;
  hold.measurementAge_s = 0.0;
  const ControllerCommand out = controller_.update(t, tracked, hold);
  MonitorItem item;
  item.time_s = t;
  item.position_m = tracked.position_m;
  item.setpointAbscissa_m = controller_.setpointAbscissa_m();
  item.setpointSpeed = controller_.setpointSpeed();
  item.sequence = sequence_;
  if (!paused_)
    controller_.advanceSetpoint(out.seenAbscissa_m);
  item.waiting_s = paused_ ? 0.0 : controller_.waiting_s();
  const auto computed = std::chrono::steady_clock::now();

  RealtimeSample& sample = samples_[static_cast<std::size_t>(sequence_)];
  sample.time_s = t;
  sample.trackedPosition_m = position.position_m;
  sample.estimatedPosition_m = tracked.position_m;
  sample.estimatedVelocity_m_per_s = tracked.velocity_m_per_s;
  sample.setpointAbscissa_m = item.setpointAbscissa_m;
  sample.gradient_T_per_m = out.output.gradient_T_per_m;
  sample.saturated = out.output.saturated;
  sample.compute_ns = std::chrono::duration<double, std::nano>(computed - begin).count();
  sample.age_us = 1e6 * (position.receivedAt_s - position.measuredAt_s);
  sample.linkIn_us = 1e6 * (handed_s - position.receivedAt_s);
  ++sequence_;

  // The waveform step: one command per gradient update period at most, and
  // none once a stop is decided (the ramp-down follows instead).
  bool keepGoing = true;
  const Eigen::Vector3d& g = out.output.gradient_T_per_m;
  const ScannerLimits& limits = model_.parameters().scanner;
  if (stopped()) {
    keepGoing = false;
  } else if (handed_s - lastSent_s_ >= updatePeriod_s_ - 0.25 * samplePeriod_s_) {
    // The interlock: the scanner may play only what its limits allow. The
    // ramp's length comes from the slew and nerve-stimulation limits, so the
    // amplitude is what remains to check.
    const double gmax = limits.maxGradient_T_per_m * (1.0 + kSafetyLimitSlack);
    if (!g.allFinite() || g.cwiseAbs().maxCoeff() > gmax) {
      requestStop(
        TerminationReason::Interlock,
        StopCause::Interlock,
        { g.allFinite() ? g.cwiseAbs().maxCoeff() * 1e3 : NAN, limits.maxGradient_T_per_m * 1e3 });
      keepGoing = false;
    } else {
      waveform_.submit(g);
      waveform_.onUpdateTick(handed_s - startWall_s_.load(std::memory_order_relaxed));
      const Eigen::Vector3d scanner = options_.scannerFromPatient * g;
      const auto shaped = std::chrono::steady_clock::now();
      sample.waveform_ns = std::chrono::duration<double, std::nano>(shaped - computed).count();
      const double writing = now();
      if (!link_.sendGradient(writing, scanner)) {
        linkDown_.store(true, std::memory_order_relaxed);
        requestStop(TerminationReason::Disconnect, StopCause::SendFailed);
        keepGoing = false;
      } else {
        const double written = now();
        messagesOut_.fetch_add(1, std::memory_order_relaxed);
        lastSent_s_ = handed_s;
        finalGradient_T_per_m_ = g;
        const double latency_us = 1e6 * (written - position.receivedAt_s);
        sample.latency_us = latency_us;
        sample.linkOut_us = 1e6 * (written - writing);
        if (written - position.receivedAt_s > options_.deadline_s)
          ++deadlineMisses_;
        if (options_.observer) {
          ObservedItem seen;
          seen.time_s = t;
          seen.measuredAt_s = position.measuredAt_s;
          seen.position_m = tracked.position_m;
          seen.gradient_T_per_m = g;
          if (!observed_.tryPush(seen))
            observerDrops_.fetch_add(1, std::memory_order_relaxed);
        }
      }
    }
  }
  // The copy for the fixture monitor, after the write: its checks are off
  // the critical path, and a stop it decides is seen before the next write.
  if (!tracked_.tryPush(item))
    ++overruns_;
  wakeAll();
  return keepGoing;
}

void Session::handleOperator(OperatorCommand&& command)
{
  AckItem ack;
  switch (command.action) {
    case OperatorAction::Start:
      if (!started_.load())
        started_.store(true);
      ack.text = AckText::Started;
      break;
    case OperatorAction::Pause:
      paused_ = true;
      ack.text = AckText::Paused;
      break;
    case OperatorAction::Resume:
      paused_ = false;
      ack.text = AckText::Resumed;
      break;
    case OperatorAction::Abort:
      ack.text = AckText::Aborting;
      break;
    case OperatorAction::SetTarget:
      if (!command.target_m) {
        ack.success = false;
        ack.text = AckText::TargetNeedsPosition;
      } else {
        // The path point nearest the target: the setpoint stops there and the
        // run ends when the sphere reaches it.
        const double s = model_.path().closestPoint(*command.target_m).abscissa_m;
        controller_.setTargetAbscissa(s);
        target_m_.store(s);
        ack.text = AckText::TargetAt;
        ack.value = s * 1e3;
      }
      break;
  }
  const bool abort = command.action == OperatorAction::Abort;
  if (abort)
    abortUid_.assign(command.uid); // into reserved room: no allocation
  ack.command = std::move(command);
  if (!acks_.tryPush(std::move(ack)))
    ++overruns_;
  // After the acknowledgement is queued, so that the monitor sends it.
  if (abort)
    requestStop(TerminationReason::Abort, StopCause::OperatorAbort, {}, abortUid_);
  wakeAll();
}

void Session::rampDown()
{
  // The stop: every axis to zero within the slew limit.
  const double detected = stopDetected_s_.load(std::memory_order_acquire);
  const double t = now();
  const double startWall = startWall_s_.load();
  const double runTime = startWall > 0.0 ? t - startWall : 0.0;
  const double end = waveform_.rampDown(runTime);
  rampDown_ms_ = 1e3 * ((t - detected) + (end - runTime));
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // A dropped link may still take a write or two into its socket buffer:
  // after the drop was seen, nothing sent on it counts.
  bool down = linkDown_.load(std::memory_order_relaxed) ||
              stopReason_.load() == static_cast<int>(TerminationReason::Disconnect);
  if (!down) {
    if (link_.sendGradient(now(), zero)) {
      messagesOut_.fetch_add(1, std::memory_order_relaxed);
      zeroDelivered_ = true;
    } else {
      down = true;
    }
  }
  if (down) {
    linkDown_.store(true, std::memory_order_relaxed);
    // The scanner went away with the coils on: reach it again to say zero.
    if (link_.reconnect(options_.reconnectFor_s) && link_.sendGradient(now(), zero)) {
      messagesOut_.fetch_add(1, std::memory_order_relaxed);
      zeroDelivered_ = true;
      reconnected_.store(true, std::memory_order_relaxed);
    }
    // Otherwise nothing more the navigator can do: the scanner's own
    // watchdog must ramp down.
  }
  // What was commanded last is zero: the navigator commands nothing after a stop.
  finalGradient_T_per_m_.setZero();
  controlDone_.store(true, std::memory_order_release);
  wakeAll();
}

void Session::judge(const MonitorItem& item)
{
  const NavigationOptions& o = model_.options();
  const ClosestPathPoint seen = model_.path().closestPoint(item.position_m, monitorHint_m_);
  monitorHint_m_ = seen.abscissa_m;
  const Eigen::Vector3d foot = model_.path().position(seen.abscissa_m);
  const double squared = (item.position_m - foot).squaredNorm();
  const bool outside = monitor_.observe(item.time_s,
                                        seen.abscissa_m,
                                        squared,
                                        model_.corridorRadius_m(seen.abscissa_m),
                                        samplePeriod_s_);
  RealtimeSample& sample = samples_[static_cast<std::size_t>(item.sequence)];
  sample.abscissa_m = seen.abscissa_m;
  sample.deviation_m = std::sqrt(squared);
  sample.insideCorridor = !outside;
  // The fixture before the target: outside the corridor is an exit wherever
  // it is (beyond either end of the path too), and only a sphere inside it,
  // close to the target point, has reached it.
  if (options_.stopOnCorridorExit) {
    if (const auto stop = monitor_.judgeCorridor(item.time_s)) {
      requestStop(stop->reason, stop->message);
      return;
    }
  }
  const double target = target_m_.load();
  if (!monitor_.outside() && seen.abscissa_m >= target - o.targetTolerance_m &&
      (item.position_m - model_.path().position(target)).norm() <=
        model_.corridorRadius_m(target)) {
    requestStop(TerminationReason::ReachedTarget,
                "reached the target after " + seconds(item.time_s));
    return;
  }
  if (const auto stop = monitor_.judgeSetpoint(
        item.time_s, item.setpointAbscissa_m, item.setpointSpeed, seen.abscissa_m)) {
    requestStop(stop->reason, stop->message);
    return;
  }
  if (const auto stop = monitor_.judgeWaiting(
        item.waiting_s, item.setpointAbscissa_m - seen.abscissa_m, seen.abscissa_m)) {
    requestStop(stop->reason, stop->message);
  }
}

void Session::sendAcks()
{
  AckItem ack;
  while (acks_.tryPop(ack)) {
    if (linkDown_.load(std::memory_order_relaxed))
      continue;
    if (link_.sendAck(ack.command, ack.success, ack.message()))
      messagesOut_.fetch_add(1, std::memory_order_relaxed);
  }
}

void Session::monitorThread()
{
  const NavigationOptions& o = model_.options();
  const double begun = now();
  // The watchdog looks at least four times per T_p.
  const double look_s = 0.25 * samplePeriod_s_;
  while (!controlDone_.load(std::memory_order_acquire)) {
    sleepUntil(
      [&] {
        return !tracked_.empty() || !acks_.empty() || controlDone_.load(std::memory_order_acquire);
      },
      false,
      look_s);
    sendAcks();
    MonitorItem item;
    while (tracked_.tryPop(item)) {
      if (!stopped())
        judge(item);
      judged_.store(item.sequence + 1, std::memory_order_release);
    }
    if (stopped())
      continue; // until the control thread has sent the zero
    if (interrupt_ && interrupt_->load()) {
      requestStop(TerminationReason::Abort, "interrupted (Ctrl-C)");
      continue;
    }
    const double t = now();
    if (!started_.load()) {
      if (t - begun > options_.firstPositionTimeout_s) {
        requestStop(TerminationReason::TrackingLoss,
                    "no tracked position arrived within " +
                      seconds(options_.firstPositionTimeout_s));
      }
      continue;
    }
    const double last = lastPosition_s_.load(std::memory_order_relaxed);
    if (last > 0.0) {
      if (const auto stop = monitor_.judgeTracking(t - last)) {
        requestStop(stop->reason, stop->message);
        continue;
      }
    }
    const double startWall = startWall_s_.load();
    if (startWall > 0.0 && t - startWall > o.timeLimit_s) {
      requestStop(TerminationReason::TimeLimit,
                  "time limit " + seconds(o.timeLimit_s) + " reached");
    }
  }
  // After the zero: the acknowledgements still queued, and why it stopped.
  sendAcks();
  const TerminationReason reason = static_cast<TerminationReason>(stopReason_.load());
  if (!linkDown_.load(std::memory_order_relaxed)) {
    sendStatus(reason != TerminationReason::ReachedTarget,
               "stopped: " + terminationReasonName(reason),
               stopMessage());
  } else if (reconnected_.load(std::memory_order_relaxed)) {
    sendStatus(
      true, "stopped: disconnect", "reconnected after the drop to ramp the gradients to zero");
  }
  monitorDone_.store(true, std::memory_order_release);
  wakeAll();
}

void Session::observerThread()
{
  LoopObserver& observer = *options_.observer;
  bool running = false;
  for (;;) {
    sleepUntil([&] { return !observed_.empty() || monitorDone_.load(std::memory_order_acquire); },
               false,
               0.05);
    ObservedItem item;
    while (observed_.tryPop(item)) {
      if (!running) {
        running = true;
        observer.onStatus(false, "running", "the navigator is steering the sphere");
      }
      observer.onUpdate(item.time_s, item.measuredAt_s, item.position_m, item.gradient_T_per_m);
    }
    if (monitorDone_.load(std::memory_order_acquire) && observed_.empty())
      break;
  }
  const TerminationReason reason = static_cast<TerminationReason>(stopReason_.load());
  const std::string message = stopMessage();
  observer.onStatus(reason != TerminationReason::ReachedTarget,
                    "stopped: " + terminationReasonName(reason),
                    message);
}

RealtimeReport Session::run()
{
  const double begun = now();
  if (!options_.safetyOverride.empty()) {
    // The first STATUS says that the plan was flown against its verdict,
    // before any command leaves.
    sendStatus(true,
               "safety overridden",
               "the plan's verdict is not safe (" + options_.safetyOverride +
                 "); flown with --override-safety");
  }
  // Named (top -H, gdb, the allocation test): at most 15 characters.
  const auto named = [](const char* name, auto body) {
    return std::thread([name, body] {
      pthread_setname_np(pthread_self(), name);
      body();
    });
  };
  std::thread control = named("mrnav-control", [this] { controlThread(); });
  std::thread monitor = named("mrnav-monitor", [this] { monitorThread(); });
  std::thread observer;
  if (options_.observer)
    observer = named("mrnav-observe", [this] { observerThread(); });
  control.join();
  monitor.join();
  if (observer.joinable())
    observer.join();
  link_.shutdown();
  const double ended = now();

  RealtimeReport report;
  report.stoppedReason = static_cast<TerminationReason>(stopReason_.load());
  report.message = stopMessage();
  report.safetyOverride = options_.safetyOverride;
  report.reachedTarget = report.stoppedReason == TerminationReason::ReachedTarget;
  report.duration_s = ended - begun;
  report.corridorViolations = monitor_.violations();
  if (monitor_.observations() > 0) {
    report.maxDeviation_m = std::sqrt(monitor_.maxSquaredDeviation_m2());
    report.rmsDeviation_m =
      std::sqrt(monitor_.sumSquaredDeviation_m2() / double(monitor_.observations()));
  }
  report.samples.assign(samples_.begin(), samples_.begin() + sequence_);
  summariseStages(&report);
  report.deadlineMisses = deadlineMisses_;
  report.monitorBehind = monitorBehind_;
  report.messagesIn = messagesIn_;
  report.messagesOut = messagesOut_.load();
  report.positionsUsed = sequence_;
  report.stalePositions = stale_;
  report.positionsWithoutTimestamp = withoutTimestamp_;
  report.futureTimestamps = futureTimestamps_;
  report.rejectedPositions = tracker_.rejectedMeasurements();
  report.meanInnovationSquared = tracker_.meanInnovationSquared();
  report.maxClockLead_ms = maxClockLead_s_ * 1e3;
  report.garbledMessages = garbled_;
  report.queueOverruns = overruns_;
  report.observerDrops = observerDrops_.load();
  if (report.duration_s > 0.0) {
    report.messageRateIn_hz = report.messagesIn / report.duration_s;
    report.messageRateOut_hz = report.messagesOut / report.duration_s;
  }
  report.rampDown_ms = rampDown_ms_;
  report.finalGradient_T_per_m = finalGradient_T_per_m_;
  report.zeroDelivered = zeroDelivered_;
  report.controlScheduling = realtimeSchedulingText(options_.controlPriority, schedulingError_);
  return report;
}

} // namespace

int requestRealtimePriority(int priority)
{
  if (priority <= 0)
    return 0;
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
}

std::string realtimeSchedulingText(int priority, int error)
{
  const std::string fifo = "SCHED_FIFO " + std::to_string(priority);
  if (priority <= 0)
    return "the default scheduler (no real-time priority asked)";
  if (error == 0)
    return fifo;
  return "the default scheduler (" + fifo + " refused: " + std::strerror(error) +
         "; needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " + std::to_string(priority) + ")";
}

RealtimeReport combinedReport(const std::vector<RealtimeReport>& runs)
{
  RealtimeReport all;
  if (runs.empty())
    return all;
  all = runs.back();
  all.samples.clear();
  all.reachedTarget = true;
  all.duration_s = 0.0;
  all.maxDeviation_m = 0.0;
  all.deadlineMisses = all.messagesIn = all.messagesOut = all.positionsUsed = 0;
  all.monitorBehind = 0;
  all.stalePositions = all.garbledMessages = all.queueOverruns = all.observerDrops = 0;
  all.positionsWithoutTimestamp = all.futureTimestamps = 0;
  all.maxClockLead_ms = 0.0;
  all.corridorViolations = 0;
  all.rampDown_ms = 0.0;
  all.zeroDelivered = true;
  double squared = 0.0, offset = 0.0;
  bool stoppedShort = false;
  for (const RealtimeReport& r : runs) {
    if (!r.reachedTarget && !stoppedShort) {
      stoppedShort = true;
      all.stoppedReason = r.stoppedReason;
      all.message = r.message;
    }
    all.reachedTarget = all.reachedTarget && r.reachedTarget;
    all.duration_s += r.duration_s;
    all.maxDeviation_m = std::max(all.maxDeviation_m, r.maxDeviation_m);
    squared += r.rmsDeviation_m * r.rmsDeviation_m * double(r.positionsUsed);
    all.corridorViolations += r.corridorViolations;
    all.deadlineMisses += r.deadlineMisses;
    all.monitorBehind += r.monitorBehind;
    all.messagesIn += r.messagesIn;
    all.messagesOut += r.messagesOut;
    all.positionsUsed += r.positionsUsed;
    all.stalePositions += r.stalePositions;
    all.positionsWithoutTimestamp += r.positionsWithoutTimestamp;
    all.futureTimestamps += r.futureTimestamps;
    all.maxClockLead_ms = std::max(all.maxClockLead_ms, r.maxClockLead_ms);
    all.garbledMessages += r.garbledMessages;
    all.queueOverruns += r.queueOverruns;
    all.observerDrops += r.observerDrops;
    all.rampDown_ms = std::max(all.rampDown_ms, r.rampDown_ms);
    all.zeroDelivered = all.zeroDelivered && r.zeroDelivered;
    for (RealtimeSample sample : r.samples) {
      sample.time_s += offset;
      all.samples.push_back(sample);
    }
    if (!r.samples.empty())
      offset += r.samples.back().time_s;
  }
  if (all.positionsUsed > 0)
    all.rmsDeviation_m = std::sqrt(squared / double(all.positionsUsed));
  summariseStages(&all);
  if (all.duration_s > 0.0) {
    all.messageRateIn_hz = all.messagesIn / all.duration_s;
    all.messageRateOut_hz = all.messagesOut / all.duration_s;
  }
  return all;
}

NavigationResult navigationResultOf(const NavigationModel& model, const RealtimeReport& report)
{
  NavigationResult result;
  const double length = model.path().length_m();
  for (const RealtimeSample& s : report.samples) {
    SampleState known;
    known.time_s = s.time_s;
    known.abscissa_m = s.abscissa_m;
    known.lumenAbscissa_m = std::clamp(s.abscissa_m, 0.0, length);
    known.tangent = model.path().derivatives(known.lumenAbscissa_m).first.normalized();
    known.position_m = s.estimatedPosition_m;
    known.measuredPosition_m = s.trackedPosition_m;
    known.velocity_m_per_s = s.estimatedVelocity_m_per_s;
    known.setpointAbscissa_m = s.setpointAbscissa_m;
    known.setpointSpeed_m_per_s = model.speedSetpointAt(s.setpointAbscissa_m).speed_m_per_s;
    known.deviation_m = s.deviation_m;
    known.vesselRadius_m = model.path().radius_m(known.lumenAbscissa_m);
    known.corridorRadius_m = model.corridorRadius_m(known.lumenAbscissa_m);
    known.gradient_T_per_m = s.gradient_T_per_m;
    known.saturated = s.saturated;
    known.insideCorridor = s.insideCorridor;
    result.samples.push_back(sampleRow(model, known));
    result.trajectory.push_back(trajectoryPointOf(result.samples.back()));
  }
  NavigationSummary& summary = result.summary;
  summary.reachedTarget = report.reachedTarget;
  summary.termination = report.stoppedReason;
  summary.message = report.message;
  summary.pathLength_m = length;
  if (!report.samples.empty()) {
    summary.simulatedTime_s = report.samples.back().time_s;
    summary.finalAbscissa_m = report.samples.back().abscissa_m;
    summary.finalLag_m = report.samples.back().setpointAbscissa_m - summary.finalAbscissa_m;
    if (report.reachedTarget)
      summary.transitTime_s = summary.simulatedTime_s;
  }
  summary.maxDeviation_m = report.maxDeviation_m;
  summary.rmsDeviation_m = report.rmsDeviation_m;
  summary.corridorViolations = report.corridorViolations;
  summary.controllerUpdates = static_cast<std::size_t>(report.positionsUsed);
  long saturated = 0;
  for (const NavigationSample& row : result.samples) {
    summary.maxAbsGradient_T_per_m =
      summary.maxAbsGradient_T_per_m.cwiseMax(row.gradient_T_per_m.cwiseAbs());
    summary.maxGradientNorm_T_per_m =
      std::max(summary.maxGradientNorm_T_per_m, row.gradient_T_per_m.norm());
    saturated += row.saturated;
  }
  if (!result.samples.empty())
    summary.saturationFraction = double(saturated) / double(result.samples.size());
  return result;
}

RealtimeNavigator::RealtimeNavigator(const NavigationModel& model,
                                     ScannerLink& link,
                                     RealtimeOptions options)
  : model_(model), link_(link), options_(std::move(options))
{
  if (options_.controlPriority < 0 || options_.controlPriority > 99) {
    throw std::invalid_argument("the control thread's real-time priority must be 0..99 (got " +
                                std::to_string(options_.controlPriority) + ")");
  }
}

RealtimeReport RealtimeNavigator::run(const std::atomic<bool>* interrupt)
{
  Session session(model_, link_, options_, interrupt);
  return session.run();
}

} // namespace mrnav
