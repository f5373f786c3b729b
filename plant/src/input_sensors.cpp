// Plant input: the sensors (sensors.*): tachometers, IMU, CAN bus and its faults, radar, BTM,
// GNSS, sensor faults.
#include "input_limits.hpp"
#include "input_reader.hpp"

#include <string>
#include <vector>

namespace odosil::plant::input_detail {
namespace {

// sensors.can.faults (docs/interfaces.md, "CAN bus faults"); times in s on the ns grid.
std::vector<CanFault> read_can_faults(const Reader& r, const json& cn) {
  std::vector<CanFault> out;
  const json& fa = r.array(cn, "sensors.can", "faults", 0, 64);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const std::string p = "sensors.can.faults[" + std::to_string(i) + "]";
    const json& f = fa[i];
    if (!f.is_object()) r.fail(p, "an object", &f);
    const std::string kind = r.string(f, p, "kind");
    CanFault c;
    std::set<std::string> keys = {"kind", "from_s", "until_s"};
    if (kind == "babble") {
      c.kind = CanFault::Kind::kBabble;
      keys.insert({"babble_id", "babble_dlc"});
    } else {
      if (kind == "lost") c.kind = CanFault::Kind::kLost;
      else if (kind == "corrupt") c.kind = CanFault::Kind::kCorrupt;
      else if (kind == "duplicate") c.kind = CanFault::Kind::kDuplicate;
      else if (kind == "jitter") c.kind = CanFault::Kind::kJitter;
      else r.fail(r.join(p, "kind"), "one of lost, corrupt, duplicate, jitter, babble", &f.at("kind"));
      keys.insert({"probability", "ids"});
      if (kind == "jitter") keys.insert("max_jitter_s");
    }
    r.object(f, p, keys);
    const double from_s = r.number(f, p, "from_s", 0.0, 1e7);
    const double until_s = r.number(f, p, "until_s", from_s, 1e7);
    c.from_ns = static_cast<std::int64_t>(std::llround(from_s * 1e9));
    c.until_ns = static_cast<std::int64_t>(std::llround(until_s * 1e9));
    if (c.kind == CanFault::Kind::kBabble) {
      c.babble_id = static_cast<std::uint32_t>(r.integer(f, p, "babble_id", 0, 0x7FF));
      c.babble_dlc = static_cast<int>(r.integer(f, p, "babble_dlc", 0, 8));
    } else {
      c.probability = r.number(f, p, "probability", 0.0, 1.0);
      const json& ids = r.array(f, p, "ids", 0, 64);
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const json& v = ids[k];
        const std::string pk = r.join(p, "ids") + "[" + std::to_string(k) + "]";
        if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 0x1FFFFFFF)
          r.fail(pk, "a CAN identifier in [0, 536870911]", &v);
        c.ids.push_back(static_cast<std::uint32_t>(v.get<std::int64_t>()));
      }
      if (c.kind == CanFault::Kind::kJitter)
        c.max_jitter_ns = static_cast<std::int64_t>(std::llround(r.number(f, p, "max_jitter_s", 0.0, 1.0) * 1e9));
    }
    out.push_back(c);
  }
  return out;
}

// sensors.faults (docs/interfaces.md, "Sensor faults"): window by time or by position.
std::vector<SensorFault> read_sensor_faults(const Reader& r, const json& s, std::size_t n_tachos) {
  using K = SensorFault::Kind;
  using S = SensorFault::Sensor;
  std::vector<SensorFault> out;
  const json& fa = r.array(s, "sensors", "faults", 0, 256);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const std::string p = "sensors.faults[" + std::to_string(i) + "]";
    const json& f = fa[i];
    if (!f.is_object()) r.fail(p, "an object", &f);
    SensorFault x;
    const std::string sensor = r.string(f, p, "sensor");
    const std::string kind = r.string(f, p, "kind");
    std::vector<std::pair<std::string, K>> kinds;
    if (sensor == "tacho0" || sensor == "tacho1") {
      x.sensor = sensor == "tacho0" ? S::kTacho0 : S::kTacho1;
      if ((sensor == "tacho0" ? 0U : 1U) >= n_tachos)
        r.fail(r.join(p, "sensor"), "a tachometer that exists (" + std::to_string(n_tachos) + " configured)", &f.at("sensor"));
      kinds = {{"missing_pulses", K::kMissingPulses}, {"extra_pulses", K::kExtraPulses},
               {"dead_channel", K::kDeadChannel}, {"dead", K::kDead}, {"stuck", K::kStuck},
               {"noise_burst", K::kNoiseBurst}};
    } else if (sensor == "imu") {
      x.sensor = S::kImu;
      kinds = {{"outage", K::kOutage}, {"bias_step", K::kBiasStep}};
    } else if (sensor == "radar") {
      x.sensor = S::kRadar;
      kinds = {{"outage", K::kOutage}, {"dropout", K::kDropout}, {"bias_step", K::kBiasStep}};
    } else if (sensor == "btm") {
      x.sensor = S::kBtm;
      kinds = {{"missed_balise", K::kMissedBalise}};
    } else if (sensor == "gnss") {
      x.sensor = S::kGnss;
      kinds = {{"outage", K::kOutage}, {"dropout", K::kDropout}};
    } else {
      r.fail(r.join(p, "sensor"), "one of tacho0, tacho1, imu, radar, btm, gnss", &f.at("sensor"));
    }
    bool found = false;
    std::string names;
    for (const auto& [name, k] : kinds) {
      names += (names.empty() ? "" : ", ") + name;
      if (name == kind) { x.kind = k; found = true; }
    }
    if (!found) r.fail(r.join(p, "kind"), "for sensor " + sensor + " one of " + names, &f.at("kind"));
    std::set<std::string> keys = {"sensor", "kind"};
    x.by_position = f.contains("from_m");
    if (x.by_position) keys.insert({"from_m", "until_m"});
    else keys.insert({"from_s", "until_s"});
    switch (x.kind) {
      case K::kMissingPulses: case K::kDropout: case K::kMissedBalise: keys.insert("probability"); break;
      case K::kExtraPulses: keys.insert({"probability", "pulse_width_s"}); break;
      case K::kDeadChannel: keys.insert("channel"); break;
      case K::kNoiseBurst: keys.insert({"rate_hz", "pulse_width_s"}); break;
      case K::kBiasStep:
        if (x.sensor == S::kImu) keys.insert({"accel_bias_mps2", "gyro_bias_rps"});
        else keys.insert("scale_error");
        break;
      default: break;
    }
    r.object(f, p, keys);
    const std::string u = x.by_position ? "_m" : "_s";
    x.from = r.number(f, p, "from" + u, x.by_position ? -1e7 : 0.0, 1e7);
    x.until = r.number(f, p, "until" + u, x.from, 1e7);
    if (keys.count("probability")) x.probability = r.number(f, p, "probability", 0.0, 1.0);
    if (keys.count("pulse_width_s")) x.pulse_width_s = r.number(f, p, "pulse_width_s", 1e-9, 1e-2);
    if (keys.count("channel")) x.channel = static_cast<int>(r.integer(f, p, "channel", 0, 1));
    if (keys.count("rate_hz")) x.rate_hz = r.number(f, p, "rate_hz", 0.0, 1e6, true);
    if (keys.count("accel_bias_mps2")) {
      r.vec3(f, p, "accel_bias_mps2", -100.0, 100.0, x.accel_bias_mps2);
      r.vec3(f, p, "gyro_bias_rps", -10.0, 10.0, x.gyro_bias_rps);
    }
    if (keys.count("scale_error")) x.scale_error = r.number(f, p, "scale_error", -0.5, 0.5);
    out.push_back(x);
  }
  return out;
}

// track.balises, track.radar_surface, track.gnss_available (optional keys).
// sensors.radar, sensors.btm, sensors.gnss (optional keys; present = fitted).
void read_radar_btm_gnss(const Reader& r, const json& s, PlantInput& in) {
  if (s.contains("radar")) {
    const std::string p = "sensors.radar";
    const json& j = r.sub(s, "sensors", "radar",
                          {"rate_hz", "beam_angle_rad", "mounting_pitch_error_rad", "dual_beam",
                           "noise_floor_mps", "noise_fraction", "min_speed_mps", "latency_s", "surfaces"});
    RadarParams& R = in.radar;
    R.enabled = true;
    R.rate_hz = r.number(j, p, "rate_hz", 20.0, 50.0);
    R.beam_angle_rad = r.number(j, p, "beam_angle_rad", 0.1, 1.4);
    R.mounting_pitch_error_rad = r.number(j, p, "mounting_pitch_error_rad", -0.2, 0.2);
    R.dual_beam = r.boolean(j, p, "dual_beam");
    R.noise_floor_mps = r.number(j, p, "noise_floor_mps", 0.0, 10.0);
    R.noise_fraction = r.number(j, p, "noise_fraction", 0.0, 0.1);
    R.min_speed_mps = r.number(j, p, "min_speed_mps", 0.0, 10.0);
    R.latency_s = r.number(j, p, "latency_s", 0.0, 1.0);
    // sensors.radar.surfaces (optional, each surface optional): radar.hpp, sensor_params.hpp
    if (j.contains("surfaces")) {
      const std::string ps = p + ".surfaces";
      const json& su = r.sub(j, p, "surfaces", {"ballast", "slab", "water", "snow"});
      const std::pair<const char*, RadarSurface> names[] = {{"ballast", RadarSurface::kBallast},
                                                            {"slab", RadarSurface::kSlab},
                                                            {"water", RadarSurface::kWater},
                                                            {"snow", RadarSurface::kSnow}};
      for (const auto& [name, surf] : names) {
        if (!su.contains(name)) continue;
        const std::string pn = ps + "." + name;
        const json& e = r.sub(su, ps, name, {"quality", "dropout_probability", "bias_fraction"});
        RadarSurfaceProperties& sp = R.surfaces[static_cast<int>(surf)];
        sp.quality = static_cast<int>(r.integer(e, pn, "quality", 0, 15));
        sp.dropout_probability = r.number(e, pn, "dropout_probability", 0.0, 1.0);
        sp.bias_fraction = r.number(e, pn, "bias_fraction", -0.5, 0.5);
      }
    }
  }
  if (s.contains("btm")) {
    const json& j = r.sub(s, "sensors", "btm", {"latency_s"});
    in.btm.latency_s = r.number(j, "sensors.btm", "latency_s", 0.0, 1.0);
  }
  if (s.contains("gnss")) {
    const std::string p = "sensors.gnss";
    const json& j = r.sub(s, "sensors", "gnss",
                          {"rate_hz", "position_sigma_m", "position_correlation_time_s", "speed_sigma_mps",
                           "latency_s"});
    GnssParams& G = in.gnss;
    G.enabled = true;
    G.rate_hz = r.number(j, p, "rate_hz", 0.1, 50.0);
    G.position_sigma_m = r.number(j, p, "position_sigma_m", 0.0, 100.0);
    G.position_correlation_time_s = r.number(j, p, "position_correlation_time_s", 0.0, 1e5, true);
    G.speed_sigma_mps = r.number(j, p, "speed_sigma_mps", 0.0, 10.0);
    G.latency_s = r.number(j, p, "latency_s", 0.0, 2.0);
  }
}

void read_tachometers(const Reader& r, const json& s, PlantInput& in) {
  const json& ta = r.array(s, "sensors", "tachometers", 0, 16);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    std::string p = "sensors.tachometers[" + std::to_string(i) + "]";
    r.object(ta[i], p, {"wheelset", "pulses_per_rev", "tooth_error_sigma_rad", "tooth_error_max_rad"});
    TachometerParams tp;
    tp.wheelset = static_cast<int>(
        r.integer(ta[i], p, "wheelset", 0, static_cast<std::int64_t>(in.vehicle.wheelsets.size()) - 1));
    tp.pulses_per_rev = static_cast<int>(r.integer(ta[i], p, "pulses_per_rev", kPulsesPerRevMin, kPulsesPerRevMax));
    if (ta[i].contains("tooth_error_sigma_rad"))
      tp.tooth_error_sigma_rad = r.number(ta[i], p, "tooth_error_sigma_rad", 0.0, 0.1);
    if (ta[i].contains("tooth_error_max_rad"))
      tp.tooth_error_max_rad = r.number(ta[i], p, "tooth_error_max_rad", 0.0, 0.1);
    in.tachometers.push_back(tp);
  }
}

void read_imu(const Reader& r, const json& s, PlantInput& in) {
  const json& im = r.sub(s, "sensors", "imu",
                         {"rate_hz", "lever_arm_m", "mounting_rpy_rad", "latency_s",
                          "accel_noise_density_mps2_per_rthz", "accel_bias_mps2",
                          "accel_bias_turn_on_sigma_mps2", "accel_bias_random_walk_mps2_per_rts",
                          "accel_scale_factor", "accel_lsb_mps2", "accel_range_mps2",
                          "gyro_noise_density_rps_per_rthz", "gyro_bias_rps",
                          "gyro_bias_turn_on_sigma_rps", "gyro_bias_random_walk_rps_per_rts",
                          "gyro_scale_factor", "gyro_lsb_rps", "gyro_range_rps"});
  const std::string ip = "sensors.imu";
  ImuParams& m = in.imu;
  m.rate_hz = r.number(im, ip, "rate_hz", 0.0, 10000.0, true);
  r.vec3(im, ip, "lever_arm_m", -100.0, 100.0, m.lever_arm_m);
  r.vec3(im, ip, "mounting_rpy_rad", -3.15, 3.15, m.mounting_rpy_rad);
  m.latency_s = r.number(im, ip, "latency_s", 0.0, 1.0);
  m.accel_noise_density_mps2_per_rthz = r.number(im, ip, "accel_noise_density_mps2_per_rthz", 0.0, 1.0);
  r.vec3(im, ip, "accel_bias_mps2", -100.0, 100.0, m.accel_bias_mps2);
  m.accel_bias_turn_on_sigma_mps2 = r.number(im, ip, "accel_bias_turn_on_sigma_mps2", 0.0, 10.0);
  m.accel_bias_random_walk_mps2_per_rts = r.number(im, ip, "accel_bias_random_walk_mps2_per_rts", 0.0, 1.0);
  r.vec3(im, ip, "accel_scale_factor", -0.5, 0.5, m.accel_scale_factor);
  m.accel_lsb_mps2 = r.number(im, ip, "accel_lsb_mps2", 0.0, 1.0);
  m.accel_range_mps2 = r.number(im, ip, "accel_range_mps2", 1.0, 10000.0);
  m.gyro_noise_density_rps_per_rthz = r.number(im, ip, "gyro_noise_density_rps_per_rthz", 0.0, 1.0);
  r.vec3(im, ip, "gyro_bias_rps", -10.0, 10.0, m.gyro_bias_rps);
  m.gyro_bias_turn_on_sigma_rps = r.number(im, ip, "gyro_bias_turn_on_sigma_rps", 0.0, 1.0);
  m.gyro_bias_random_walk_rps_per_rts = r.number(im, ip, "gyro_bias_random_walk_rps_per_rts", 0.0, 1.0);
  r.vec3(im, ip, "gyro_scale_factor", -0.5, 0.5, m.gyro_scale_factor);
  m.gyro_lsb_rps = r.number(im, ip, "gyro_lsb_rps", 0.0, 1.0);
  m.gyro_range_rps = r.number(im, ip, "gyro_range_rps", 0.01, 1000.0);
}

}  // namespace

void read_sensors(const Reader& r, const json& doc, PlantInput& in) {
  const json& s = r.sub(doc, "", "sensors", {"tachometers", "imu", "can", "radar", "btm", "gnss", "faults"});
  read_tachometers(r, s, in);
  read_imu(r, s, in);
  const json& cn = r.sub(s, "sensors", "can", {"bitrate_bps", "faults"});
  in.can_bitrate_bps = r.integer(cn, "sensors.can", "bitrate_bps", 10000, 1000000);
  if (cn.contains("faults")) in.can_faults = read_can_faults(r, cn);
  read_radar_btm_gnss(r, s, in);
  if (s.contains("faults")) in.sensor_faults = read_sensor_faults(r, s, in.tachometers.size());
}

}  // namespace odosil::plant::input_detail
