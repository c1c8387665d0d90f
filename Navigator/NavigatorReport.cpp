#include "NavigatorReport.h"

#include <json/json.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace mrnav {

namespace {

Json::Value latencyJson(const LatencySummary& s)
{
  Json::Value v;
  v["median"] = s.median_us;
  v["p99"] = s.p99_us;
  v["max"] = s.max_us;
  v["count"] = Json::Int64(s.count);
  return v;
}

Json::Value vectorJson(const Eigen::Vector3d& v, double scale)
{
  Json::Value a(Json::arrayValue);
  for (int i = 0; i < 3; ++i)
    a.append(v[i] * scale);
  return a;
}

} // namespace

std::string navigatorReportJson(const RealtimeReport& report,
                                const ScannerReport* scanner,
                                double offlineMaxDeviation_m,
                                const std::string& fault,
                                const std::string& trackingFilter)
{
  Json::Value root;
  root["reached_target"] = report.reachedTarget;
  root["stopped_reason"] = terminationReasonName(report.stoppedReason);
  root["message"] = report.message;
  root["max_deviation_mm"] = report.maxDeviation_m * 1e3;
  root["rms_deviation_mm"] = report.rmsDeviation_m * 1e3;
  root["corridor_violations"] = report.corridorViolations;
  root["control_latency_us"] = latencyJson(report.controlLatency);
  root["compute_us"] = latencyJson(report.computeTime);
  // The control latency's stages, on the control thread (RealtimeSample).
  root["link_in_us"] = latencyJson(report.linkInTime);
  root["waveform_us"] = latencyJson(report.waveformTime);
  root["link_out_us"] = latencyJson(report.linkOutTime);
  root["monitor_behind"] = Json::Int64(report.monitorBehind);
  root["control_scheduling"] = report.controlScheduling;
  root["tracking_age_us"] = latencyJson(report.trackingAge);
  root["deadline_misses"] = Json::Int64(report.deadlineMisses);
  root["updates"] = Json::Int64(report.positionsUsed);
  root["messages_in"] = Json::Int64(report.messagesIn);
  root["messages_out"] = Json::Int64(report.messagesOut);
  root["message_rate_in_hz"] = report.messageRateIn_hz;
  root["message_rate_out_hz"] = report.messageRateOut_hz;
  root["stale_positions"] = Json::Int64(report.stalePositions);
  root["positions_without_timestamp"] = Json::Int64(report.positionsWithoutTimestamp);
  root["future_timestamps"] = Json::Int64(report.futureTimestamps);
  root["rejected_positions"] = Json::Int64(report.rejectedPositions);
  root["mean_innovation_squared"] =
    report.meanInnovationSquared > 0.0 ? Json::Value(report.meanInnovationSquared) : Json::Value();
  root["max_clock_lead_ms"] = report.maxClockLead_ms;
  root["garbled_messages"] = Json::Int64(report.garbledMessages);
  root["queue_overruns"] = Json::Int64(report.queueOverruns);
  root["ramp_down_ms"] = report.rampDown_ms;
  root["final_gradient_mT_per_m"] = vectorJson(report.finalGradient_T_per_m, 1e3);
  root["zero_delivered"] = report.zeroDelivered;
  root["duration_s"] = report.duration_s;
  root["override_safety"] = !report.safetyOverride.empty();
  if (!report.safetyOverride.empty())
    root["safety_override"] = report.safetyOverride;
  root["exit_status"] = navigatorExitStatus(report);
  root["fault"] = fault;
  root["tracking_filter"] = trackingFilter;
  if (offlineMaxDeviation_m >= 0.0)
    root["offline_max_deviation_mm"] = offlineMaxDeviation_m * 1e3;
  if (scanner) {
    Json::Value s;
    s["true_max_deviation_mm"] = scanner->maxDeviation_m * 1e3;
    s["final_coils_mT_per_m"] = vectorJson(scanner->finalCoils_T_per_m, 1e3);
    s["connections"] = Json::Int64(scanner->connections);
    s["commands_received"] = Json::Int64(scanner->commandsReceived);
    s["positions_sent"] = Json::Int64(scanner->positionsSent);
    s["scheduling"] = scanner->scheduling;
    root["scanner_simulator"] = s;
  }
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "  ";
  return Json::writeString(builder, root) + "\n";
}

int navigatorExitStatus(const RealtimeReport& report)
{
  if (report.stoppedReason == TerminationReason::RefusedStart)
    return 2;
  return report.reachedTarget && report.finalGradient_T_per_m.norm() == 0.0 ? 0 : 1;
}

std::string writeFileAtomically(const std::string& path, const std::string& text)
{
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary);
    if (!out)
      return "cannot write '" + path + "': " + std::strerror(errno);
    out << text;
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      return "cannot write '" + path + "'";
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    return "cannot write '" + path + "': " + why;
  }
  return {};
}

} // namespace mrnav
