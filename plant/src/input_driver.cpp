// Plant input: the driver (driver.*): initial speed and position, the phases.
#include "input_limits.hpp"
#include "input_reader.hpp"

#include <string>

namespace odosil::plant::input_detail {
namespace {

Phase read_phase(const Reader& r, const json& j, const std::string& p) {
  if (!j.is_object()) r.fail(p, "an object", &j);
  const std::string mode = r.string(j, p, "mode");
  Phase ph;
  if (mode == "traction") {
    ph.mode = PhaseMode::kTraction;
    r.object(j, p, {"mode", "effort", "until"});
    ph.effort = r.number(j, p, "effort", 0.0, 1.0);
  } else if (mode == "cruise") {
    ph.mode = PhaseMode::kCruise;
    r.object(j, p, {"mode", "until"});
  } else if (mode == "coast") {
    ph.mode = PhaseMode::kCoast;
    r.object(j, p, {"mode", "until"});
  } else if (mode == "brake") {
    ph.mode = PhaseMode::kBrake;
    r.object(j, p, {"mode", "demand", "until"});
    ph.demand = r.number(j, p, "demand", 0.0, 1.0);
  } else if (mode == "emergency") {
    ph.mode = PhaseMode::kEmergency;
    r.object(j, p, {"mode", "until"});
    ph.demand = 1.0;
  } else if (mode == "hold") {
    ph.mode = PhaseMode::kHold;
    r.object(j, p, {"mode", "until"});
    ph.demand = 1.0;
  } else if (mode == "reversal") {
    ph.mode = PhaseMode::kReversal;
    r.object(j, p, {"mode", "until"});
    ph.demand = 1.0;
  } else {
    const json& v = j["mode"];
    r.fail(p + ".mode",
           "one of \"traction\", \"cruise\", \"coast\", \"brake\", \"emergency\", \"hold\", \"reversal\"", &v);
  }
  const std::string up = p + ".until";
  const json& u = r.sub(j, p, "until", {"speed_mps", "distance_m", "time_s", "duration_s", "standstill"});
  if (u.size() != 1)
    r.fail(up, "an object with exactly one of speed_mps, distance_m, time_s, duration_s, standstill", &u);
  if (u.contains("speed_mps")) {
    ph.until = UntilKind::kSpeed;
    ph.until_value = r.number(u, up, "speed_mps", -kSpeedMaxMps, kSpeedMaxMps);
  } else if (u.contains("distance_m")) {
    ph.until = UntilKind::kDistance;
    ph.until_value = r.number(u, up, "distance_m", -1e7, 1e7);
  } else if (u.contains("time_s")) {
    ph.until = UntilKind::kTime;
    ph.until_value = r.number(u, up, "time_s", 0.0, 1e7);
  } else if (u.contains("duration_s")) {
    ph.until = UntilKind::kDuration;
    ph.until_value = r.number(u, up, "duration_s", 0.0, 1e7);
  } else {
    ph.until = UntilKind::kStandstill;
    if (!r.boolean(u, up, "standstill")) r.fail(up + ".standstill", "true", &u["standstill"]);
  }
  // A reversal holds the brake after the handle flips: a speed or a position is never reached.
  if (ph.mode == PhaseMode::kReversal && (ph.until == UntilKind::kSpeed || ph.until == UntilKind::kDistance))
    r.fail(up, "duration_s, time_s or standstill in a reversal phase", &u);
  return ph;
}

}  // namespace

void read_driver(const Reader& r, const json& doc, PlantInput& in) {
  const json& d = r.sub(doc, "", "driver", {"initial_speed_mps", "initial_position_m", "phases"});
  in.driver.initial_speed_mps = r.number(d, "driver", "initial_speed_mps", -kSpeedMaxMps, kSpeedMaxMps);
  if (d.contains("initial_position_m"))  // optional: a track position on the track
    in.driver.initial_position_m = r.number(d, "driver", "initial_position_m", 0.0, in.track.length_m);
  const json& ph = r.array(d, "driver", "phases", 1, 10000);
  for (std::size_t i = 0; i < ph.size(); ++i)
    in.driver.phases.push_back(read_phase(r, ph[i], "driver.phases[" + std::to_string(i) + "]"));
}

}  // namespace odosil::plant::input_detail
