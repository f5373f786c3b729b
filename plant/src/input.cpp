// Validation of plant_input.json: every key is checked for presence, type and range, and
// unknown keys are rejected. Messages: "FILE: key.path: expected ..., got VALUE".
#include "odosil/plant/input.hpp"
#include "odosil/plant/track.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace odosil::plant {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& expected,
                         const json* got) const {
    std::string g = got == nullptr ? std::string("nothing (missing key)") : shown(*got);
    throw InputError(file_ + ": " + path + ": expected " + expected + ", got " + g);
  }

  /// Checks that `j` is an object whose keys are all in `allowed`.
  void object(const json& j, const std::string& path,
              const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(path.empty() ? "(document)" : path, "an object", &j);
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (allowed.count(it.key()) == 0) {
        std::string known;
        for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
        throw InputError(file_ + ": " + join(path, shown_key(it.key())) +
                         ": unknown key (expected one of: " + known + ")");
      }
    }
  }

  const json& at(const json& obj, const std::string& path, const std::string& key,
                 const std::string& expected) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), expected, nullptr);
    return *it;
  }

  /// A number in [lo, hi] (or (lo, hi] when lo_open).
  double number(const json& obj, const std::string& path, const std::string& key, double lo,
                double hi, bool lo_open = false) const {
    std::string expected = describe(lo, hi, lo_open);
    const json& v = at(obj, path, key, expected);
    if (!v.is_number()) fail(join(path, key), expected, &v);
    double x = v.get<double>();
    bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
    if (!ok) fail(join(path, key), expected, &v);
    return x;
  }

  std::int64_t integer(const json& obj, const std::string& path, const std::string& key,
                       std::int64_t lo, std::int64_t hi) const {
    std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const json& v = at(obj, path, key, expected);
    if (!v.is_number_integer()) fail(join(path, key), expected, &v);
    std::int64_t x = v.get<std::int64_t>();
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(join(path, key), expected, &v);
    if (x < lo || x > hi) fail(join(path, key), expected, &v);
    return x;
  }

  bool boolean(const json& obj, const std::string& path, const std::string& key) const {
    const json& v = at(obj, path, key, "true or false");
    if (!v.is_boolean()) fail(join(path, key), "true or false", &v);
    return v.get<bool>();
  }

  /// A string without control characters: the plant writes strings (scenario, vehicle.name)
  /// into its stream's header, where the runner and the harness show them.
  std::string string(const json& obj, const std::string& path, const std::string& key) const {
    const json& v = at(obj, path, key, "a string");
    if (!v.is_string()) fail(join(path, key), "a string", &v);
    const std::string& s = v.get_ref<const std::string&>();
    for (const unsigned char c : s)
      if (c < 0x20 || c == 0x7F) fail(join(path, key), "a string without control characters", &v);
    return s;
  }

  const json& array(const json& obj, const std::string& path, const std::string& key,
                    std::size_t min_size, std::size_t max_size) const {
    std::string expected = "an array of " + std::to_string(min_size) + ".." +
                           std::to_string(max_size) + " items";
    const json& v = at(obj, path, key, expected);
    if (!v.is_array() || v.size() < min_size || v.size() > max_size)
      fail(join(path, key), expected, &v);
    return v;
  }

  const json& sub(const json& obj, const std::string& path, const std::string& key,
                  const std::set<std::string>& allowed) const {
    const json& v = at(obj, path, key, "an object");
    object(v, join(path, key), allowed);
    return v;
  }

  void vec3(const json& obj, const std::string& path, const std::string& key, double lo,
            double hi, double out[3]) const {
    const json& a = array(obj, path, key, 3, 3);
    std::string expected = describe(lo, hi, false);
    for (std::size_t i = 0; i < 3; ++i) {
      const json& v = a[i];
      std::string p = join(path, key) + "[" + std::to_string(i) + "]";
      if (!v.is_number()) fail(p, expected, &v);
      double x = v.get<double>();
      if (!(std::isfinite(x) && x >= lo && x <= hi)) fail(p, expected, &v);
      out[i] = x;
    }
  }

  const std::string& file() const { return file_; }

  /// A value as a message shows it: its JSON text (ASCII, control characters escaped), cut to
  /// kShownMax characters with its full size (a 100 000-zone array is not repeated).
  static std::string shown(const json& v) {
    std::string text = v.dump(-1, ' ', true, json::error_handler_t::replace);  // ensure_ascii: DEL and non-ASCII as \uXXXX
    if (text.size() <= kShownMax) return text;
    return text.substr(0, kShownMax - 40) + "... (" + std::to_string(text.size()) + " characters)";
  }
  /// A key as a message shows it: as is when it is short and made of letters, digits, '_'
  /// and '-' (every key the plant knows), else quoted as JSON (escaped) and cut.
  static std::string shown_key(const std::string& key) {
    bool plain = !key.empty() && key.size() <= 64;
    for (const unsigned char c : key)
      plain = plain && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
    if (plain) return key;
    // cut inside the quotes (a cut UTF-8 sequence is replaced, not thrown as invalid)
    const std::string cut = key.size() > 48 ? key.substr(0, 48) + "..." : key;
    return json(cut).dump(-1, ' ', true, json::error_handler_t::replace);
  }
  static constexpr std::size_t kShownMax = 200;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  static std::string fmt(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  }
  static std::string describe(double lo, double hi, bool lo_open) {
    const double inf = std::numeric_limits<double>::infinity();
    if (hi == inf && lo == -inf) return "a number";
    if (hi == inf) return std::string("a number ") + (lo_open ? "> " : ">= ") + fmt(lo);
    return std::string("a number in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]";
  }

  std::string file_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

DavisParams read_davis(const Reader& r, const json& obj, const std::string& path,
                       const std::string& key) {
  const json& d = r.sub(obj, path, key, {"a_N", "b_N_per_mps", "c_N_per_mps2"});
  std::string p = Reader::join(path, key);
  DavisParams out;
  out.a_N = r.number(d, p, "a_N", 0.0, kInf);
  out.b_N_per_mps = r.number(d, p, "b_N_per_mps", 0.0, kInf);
  out.c_N_per_mps2 = r.number(d, p, "c_N_per_mps2", 0.0, kInf);
  return out;
}

template <typename Zone, typename ReadValue>
std::vector<Zone> read_zones(const Reader& r, const json& obj, const std::string& path,
                             const std::string& key, const std::string& value_key,
                             ReadValue read_value) {
  const json& a = r.array(obj, path, key, 1, 100000);
  std::vector<Zone> zones;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::string p = Reader::join(path, key) + "[" + std::to_string(i) + "]";
    r.object(a[i], p, {"from_m", value_key});
    Zone z;
    z.from_m = r.number(a[i], p, "from_m", 0.0, kInf);
    if (i == 0 && z.from_m != 0.0) r.fail(p + ".from_m", "0 (the first zone starts at 0)", &a[i]["from_m"]);
    if (i > 0 && !(z.from_m > zones.back().from_m))
      r.fail(p + ".from_m", "a number > the previous zone's from_m", &a[i]["from_m"]);
    read_value(a[i], p, z);
    zones.push_back(z);
  }
  return zones;
}

// An adhesion zone: {from_m, mu} (Polach, model optional) or {from_m, model: "energy", mu_d, mu_r}.
std::vector<AdhesionZone> read_adhesion_zones(const Reader& r, const json& obj, const std::string& path) {
  const json& a = r.array(obj, path, "adhesion", 1, 100000);
  std::vector<AdhesionZone> zones;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::string p = Reader::join(path, "adhesion") + "[" + std::to_string(i) + "]";
    if (!a[i].is_object()) r.fail(p, "an object", &a[i]);
    AdhesionZone z;
    const std::string model = a[i].contains("model") ? r.string(a[i], p, "model") : "polach";
    if (model == "polach") {
      r.object(a[i], p, {"from_m", "model", "mu"});
      z.model = AdhesionModel::kPolach;
      z.mu = r.number(a[i], p, "mu", 0.0, 1.0, true);
    } else if (model == "energy") {
      r.object(a[i], p, {"from_m", "model", "mu_d", "mu_r"});
      z.model = AdhesionModel::kEnergy;
      z.mu_d = r.number(a[i], p, "mu_d", 0.0, 1.0, true);
      z.mu_r = r.number(a[i], p, "mu_r", 0.0, 1.0, true);
      if (z.mu_r < z.mu_d) r.fail(p + ".mu_r", "a number >= mu_d", &a[i]["mu_r"]);
    } else if (model == "hysteretic") {
      r.object(a[i], p, {"from_m", "model", "mu", "mu_k", "creepage_c", "slope", "time_constant_s"});
      z.model = AdhesionModel::kHysteretic;
      z.mu = r.number(a[i], p, "mu", 0.0, 1.0, true);
      z.mu_k = r.number(a[i], p, "mu_k", 0.0, 1.0, true);
      if (z.mu_k > z.mu) r.fail(p + ".mu_k", "a number <= mu (kinematic below static friction)", &a[i]["mu_k"]);
      if (a[i].contains("creepage_c")) z.creepage_c = r.number(a[i], p, "creepage_c", 0.0, 1.0, true);
      if (a[i].contains("slope")) z.slope = r.number(a[i], p, "slope", 0.0, 1e3, true);
      if (a[i].contains("time_constant_s")) z.time_constant_s = r.number(a[i], p, "time_constant_s", 0.0, 100.0, true);
    } else {
      r.fail(p + ".model", "\"polach\", \"energy\" or \"hysteretic\"", &a[i]["model"]);
    }
    z.from_m = r.number(a[i], p, "from_m", 0.0, kInf);
    if (i == 0 && z.from_m != 0.0) r.fail(p + ".from_m", "0 (the first zone starts at 0)", &a[i]["from_m"]);
    if (i > 0 && !(z.from_m > zones.back().from_m))
      r.fail(p + ".from_m", "a number > the previous zone's from_m", &a[i]["from_m"]);
    zones.push_back(z);
  }
  return zones;
}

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
    ph.until_value = r.number(u, up, "speed_mps", -150.0, 150.0);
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

// sensors.can.faults (docs/interfaces.md, "CAN bus faults"); times in s on the ns grid.
static std::vector<CanFault> read_can_faults(const Reader& r, const json& cn) {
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
static std::vector<SensorFault> read_sensor_faults(const Reader& r, const json& s, std::size_t n_tachos) {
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
static void read_track_sensor_maps(const Reader& r, const json& k, TrackParams& t) {
  if (k.contains("balises")) {
    const json& a = r.array(k, "track", "balises", 0, 100000);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "track.balises[" + std::to_string(i) + "]";
      r.object(a[i], p, {"position_m", "group_id", "accuracy_m"});
      BaliseGroup g;
      g.position_m = r.number(a[i], p, "position_m", -1e7, 1e7);
      g.group_id = static_cast<std::uint16_t>(r.integer(a[i], p, "group_id", 0, 65535));
      g.accuracy_m = r.number(a[i], p, "accuracy_m", 0.0, 7.5);
      if (!t.balises.empty() && !(g.position_m > t.balises.back().position_m))
        r.fail(p + ".position_m", "a number > the previous balise's position_m", &a[i]["position_m"]);
      t.balises.push_back(g);
    }
  }
  auto zones = [&](const std::string& key, auto read_value) {
    const json& a = r.array(k, "track", key, 1, 100000);
    double prev = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "track." + key + "[" + std::to_string(i) + "]";
      const double from = r.number(a[i], p, "from_m", 0.0, kInf);
      if (i == 0 && from != 0.0) r.fail(p + ".from_m", "0 (the first zone starts at 0)", &a[i]["from_m"]);
      if (i > 0 && !(from > prev)) r.fail(p + ".from_m", "a number > the previous zone's from_m", &a[i]["from_m"]);
      prev = from;
      read_value(a[i], p, from);
    }
  };
  if (k.contains("radar_surface")) {
    t.radar_surface.clear();
    zones("radar_surface", [&](const json& z, const std::string& p, double from) {
      r.object(z, p, {"from_m", "surface"});
      const std::string s = r.string(z, p, "surface");
      RadarSurfaceZone rz;
      rz.from_m = from;
      if (s == "ballast") rz.surface = RadarSurface::kBallast;
      else if (s == "slab") rz.surface = RadarSurface::kSlab;
      else if (s == "water") rz.surface = RadarSurface::kWater;
      else if (s == "snow") rz.surface = RadarSurface::kSnow;
      else r.fail(p + ".surface", "one of ballast, slab, water, snow", &z.at("surface"));
      t.radar_surface.push_back(rz);
    });
  }
  if (k.contains("gnss_available")) {
    t.gnss_available.clear();
    zones("gnss_available", [&](const json& z, const std::string& p, double from) {
      r.object(z, p, {"from_m", "available"});
      t.gnss_available.push_back(GnssZone{from, r.boolean(z, p, "available")});
    });
  }
}

// vehicle.full3d (optional; every key optional, the default is Vehicle3dParams' hs-bobo value).
static void read_vehicle3d(const Reader& r, const json& v, Vehicle3dParams& P) {
  const std::string p = "vehicle.full3d";
  const json& j = r.sub(v, "vehicle", "full3d",
                        {"carbody_mass_kg", "carbody_inertia_kgm2", "wheelset_mass_kg", "wheelset_inertia_kgm2",
                         "bogie_inertia_kgm2", "bogie_distance_m", "bogie_wheelbase_m", "carbody_cg_height_m",
                         "bogie_cg_height_m", "secondary_height_m", "traction_rod_height_m", "coupler_height_m",
                         "coupler_half_length_m", "primary_half_spacing_m", "secondary_half_spacing_m",
                         "yaw_damper_half_spacing_m", "primary_k_N_per_m", "primary_c_Ns_per_m",
                         "secondary_k_N_per_m", "secondary_c_Ns_per_m", "secondary_lateral_damper_Ns_per_m",
                         "bump_stop_clearance_m", "bump_stop_k_N_per_m", "anti_roll_bar_Nm_per_rad",
                         "yaw_damper_Ns_per_m", "yaw_damper_blow_off_N", "traction_rod_k_N_per_m",
                         "traction_rod_c_Ns_per_m", "young_modulus_Pa", "poisson_ratio", "shear_modulus_Pa",
                         "kalker_c11", "kalker_c22", "rail_inclination"});
  auto num = [&](const char* key, double& out, double lo, double hi, bool lo_open) {
    if (j.contains(key)) out = r.number(j, p, key, lo, hi, lo_open);
  };
  auto vec = [&](const char* key, double* out, std::size_t n, double lo, double hi) {
    if (!j.contains(key)) return;
    const json& a = r.array(j, p, key, n, n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string pi = Reader::join(p, key) + "[" + std::to_string(i) + "]";
      std::string expected = "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      if (!a[i].is_number() || !std::isfinite(a[i].get<double>()) || a[i].get<double>() < lo || a[i].get<double>() > hi)
        r.fail(pi, expected, &a[i]);
      out[i] = a[i].get<double>();
    }
  };
  num("carbody_mass_kg", P.carbody_mass_kg, 0.0, kInf, true);
  vec("carbody_inertia_kgm2", P.carbody_inertia_kgm2, 3, 1e-3, 1e9);
  num("wheelset_mass_kg", P.wheelset_mass_kg, 0.0, kInf, true);
  vec("wheelset_inertia_kgm2", P.wheelset_inertia_kgm2, 2, 1e-3, 1e7);
  vec("bogie_inertia_kgm2", P.bogie_inertia_kgm2, 3, 1e-3, 1e8);
  if (j.contains("bogie_distance_m")) P.bogie_half_distance_m = 0.5 * r.number(j, p, "bogie_distance_m", 0.0, 100.0, true);
  if (j.contains("bogie_wheelbase_m")) P.half_wheelbase_m = 0.5 * r.number(j, p, "bogie_wheelbase_m", 0.0, 10.0, true);
  num("carbody_cg_height_m", P.carbody_cg_height_m, 0.0, 10.0, true);
  num("bogie_cg_height_m", P.bogie_cg_height_m, 0.0, 5.0, true);
  num("secondary_height_m", P.secondary_height_m, 0.0, 10.0, true);
  num("traction_rod_height_m", P.traction_rod_height_m, 0.0, 10.0, true);
  num("coupler_height_m", P.coupler_height_m, 0.0, 10.0, true);
  num("coupler_half_length_m", P.coupler_half_length_m, 0.0, 100.0, true);
  num("primary_half_spacing_m", P.primary_half_spacing_m, 0.0, 3.0, true);
  num("secondary_half_spacing_m", P.secondary_half_spacing_m, 0.0, 3.0, true);
  num("yaw_damper_half_spacing_m", P.yaw_damper_half_spacing_m, 0.0, 3.0, true);
  vec("primary_k_N_per_m", P.primary_k_N_per_m, 3, 1.0, 1e12);
  vec("primary_c_Ns_per_m", P.primary_c_Ns_per_m, 3, 0.0, 1e9);
  vec("secondary_k_N_per_m", P.secondary_k_N_per_m, 3, 1.0, 1e12);
  vec("secondary_c_Ns_per_m", P.secondary_c_Ns_per_m, 3, 0.0, 1e9);
  num("secondary_lateral_damper_Ns_per_m", P.secondary_lateral_damper_Ns_per_m, 0.0, 1e9, false);
  num("bump_stop_clearance_m", P.bump_stop_clearance_m, 0.0, 1.0, false);
  num("bump_stop_k_N_per_m", P.bump_stop_k_N_per_m, 0.0, 1e12, false);
  num("anti_roll_bar_Nm_per_rad", P.anti_roll_bar_Nm_per_rad, 0.0, 1e12, false);
  num("yaw_damper_Ns_per_m", P.yaw_damper_Ns_per_m, 0.0, 1e9, false);
  num("yaw_damper_blow_off_N", P.yaw_damper_blow_off_N, 0.0, 1e9, true);
  num("traction_rod_k_N_per_m", P.traction_rod_k_N_per_m, 0.0, 1e12, true);
  num("traction_rod_c_Ns_per_m", P.traction_rod_c_Ns_per_m, 0.0, 1e9, false);
  num("young_modulus_Pa", P.young_modulus_Pa, 1e9, 1e12, false);
  num("poisson_ratio", P.poisson_ratio, 0.0, 0.5, true);
  num("shear_modulus_Pa", P.shear_modulus_Pa, 1e9, 1e12, false);
  num("kalker_c11", P.kalker_c11, 0.0, 100.0, true);
  num("kalker_c22", P.kalker_c22, 0.0, 100.0, true);
  num("rail_inclination", P.rail_inclination, 0.0, 0.2, false);
}

// track.horizontal, track.vertical, track.irregularities (optional keys; docs/interfaces.md).
static void read_track_geometry(const Reader& r, const json& k, TrackParams& t) {
  if (k.contains("horizontal")) {
    const json& a = r.array(k, "track", "horizontal", 1, 100000);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "track.horizontal[" + std::to_string(i) + "]";
      r.object(a[i], p, {"kind", "length_m", "end_curvature_1pm", "end_cant_m"});
      const std::string kind = r.string(a[i], p, "kind");
      AlignmentElement e;
      if (kind == "straight") e.kind = AlignmentKind::kStraight;
      else if (kind == "clothoid") e.kind = AlignmentKind::kClothoid;
      else if (kind == "circular") e.kind = AlignmentKind::kCircular;
      else r.fail(p + ".kind", "one of straight, clothoid, circular", &a[i]["kind"]);
      e.length_m = r.number(a[i], p, "length_m", 0.0, 1e7, true);
      e.end_curvature_1pm = r.number(a[i], p, "end_curvature_1pm", -1.0, 1.0);
      e.end_cant_m = r.number(a[i], p, "end_cant_m", 0.0, 0.5);
      t.horizontal.push_back(e);
    }
  }
  if (k.contains("vertical")) {
    const json& a = r.array(k, "track", "vertical", 1, 100000);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = "track.vertical[" + std::to_string(i) + "]";
      r.object(a[i], p, {"station_m", "permille", "transition_radius_m"});
      GradientBreak b;
      b.station_m = r.number(a[i], p, "station_m", 0.0, 1e7);
      b.permille = r.number(a[i], p, "permille", -100.0, 100.0);
      b.transition_radius_m = r.number(a[i], p, "transition_radius_m", 0.0, 1e7);
      t.vertical.push_back(b);
    }
  }
  if (k.contains("irregularities")) {
    static const char* const kChannels[4] = {"alignment", "vertical", "gauge", "cant"};
    const json& ir = r.sub(k, "track", "irregularities", {"alignment", "vertical", "gauge", "cant"});
    for (std::size_t c = 0; c < 4; ++c) {
      if (!ir.contains(kChannels[c])) continue;
      const std::string p = std::string("track.irregularities.") + kChannels[c];
      const json& ch = ir[kChannels[c]];
      if (!ch.is_object()) r.fail(p, "an object", &ch);
      const std::string kind = r.string(ch, p, "kind");
      IrregularityChannelParams& cp = t.irregularities.channel[c];
      if (kind == "none") {
        r.object(ch, p, {"kind"});
      } else if (kind == "pattern") {
        r.object(ch, p, {"kind", "spacing_m", "samples_m", "start_m"});
        cp.kind = IrregularityChannelParams::Kind::kPattern;
        cp.pattern.spacing_m = r.number(ch, p, "spacing_m", 0.0, 100.0, true);
        if (ch.contains("start_m")) cp.pattern.start_m = r.number(ch, p, "start_m", -1e7, 1e7);
        const json& sm = r.array(ch, p, "samples_m", 2, 10000000);
        for (std::size_t j = 0; j < sm.size(); ++j) {
          const std::string pj = p + ".samples_m[" + std::to_string(j) + "]";
          if (!sm[j].is_number() || !std::isfinite(sm[j].get<double>())) r.fail(pj, "a number", &sm[j]);
          cp.pattern.samples_m.push_back(sm[j].get<double>());
        }
      } else if (kind == "psd") {
        r.object(ch, p, {"kind", "A_m_rad", "omega_c_radpm", "omega_r_radpm", "lambda_min_m", "lambda_max_m",
                         "n_components", "seed"});
        cp.kind = IrregularityChannelParams::Kind::kPsd;
        PsdSynthesisParams& q = cp.psd;
        q.psd.A_m_rad = r.number(ch, p, "A_m_rad", 0.0, kInf, true);
        q.psd.omega_c_radpm = r.number(ch, p, "omega_c_radpm", 0.0, kInf, true);
        q.psd.omega_r_radpm = r.number(ch, p, "omega_r_radpm", 0.0, kInf, true);
        q.lambda_min_m = r.number(ch, p, "lambda_min_m", 0.0, kInf, true);
        q.lambda_max_m = r.number(ch, p, "lambda_max_m", 0.0, kInf, true);
        q.n_components = static_cast<int>(r.integer(ch, p, "n_components", 1, 1000000));
        q.seed = static_cast<std::uint64_t>(r.integer(ch, p, "seed", 0, std::numeric_limits<std::int64_t>::max()));
      } else {
        r.fail(p + ".kind", "one of none, pattern, psd", &ch["kind"]);
      }
    }
  }
}

// The geometry and irregularity modules validate their own parameters (ParamError with the
// key path inside the track object); here they are checked once at parse time, so a bad
// track is an InputError (exit 2) naming the file and "track.<key path>".
static void check_track_geometry(const std::string& file, const TrackParams& t) {
  try {
    const TrackGeometry g(track_geometry_params(t));
    if (!t.horizontal.empty() && g.length_m() < t.length_m - 1e-6)
      throw ParamError("horizontal", "expected elements covering track.length_m = " + std::to_string(t.length_m) +
                                         " m, got " + std::to_string(g.length_m()) + " m in all");
  } catch (const ParamError& e) {
    std::string what = e.what();
    // Without track.vertical the gradient zones are the vertical profile.
    if (t.vertical.empty() && what.rfind("vertical[", 0) == 0) what.replace(0, 8, "gradient");
    throw InputError(file + ": track." + what);
  }
  try {
    const TrackIrregularity irr(t.irregularities);
    (void)irr;
  } catch (const ParamError& e) {
    std::string what = e.what();  // "alignment.psd.lambda_min_m: ..." -> plant input key path
    for (const char* sub : {".psd.", ".pattern."}) {
      const std::size_t at = what.find(sub);
      if (at != std::string::npos && at < what.find(':')) what.replace(at, std::string(sub).size(), ".");
    }
    throw InputError(file + ": track.irregularities." + what);
  }
}

// sensors.radar, sensors.btm, sensors.gnss (optional keys; present = fitted).
static void read_radar_btm_gnss(const Reader& r, const json& s, PlantInput& in) {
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

namespace {

// "byte 1234 (line 5, column 7)" of an offset into the text (0-based byte offset; line and
// column 1-based, the column in bytes).
std::string place(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return "byte " + std::to_string(offset) + " (line " + std::to_string(line) + ", column " +
         std::to_string(col) + ")";
}

// `text` with every byte that is not printable ASCII as \xNN (nlohmann's "last read" shows
// the bytes read as they are: a message stays one line of ASCII).
std::string printable(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xF];
    }
  }
  return out;
}

// The first offset at which arrays and objects are nested deeper than kMaxInputDepth, or
// npos. Brackets inside strings do not count. (nlohmann's parser is iterative, but its
// serializer is not: an array nested 200 000 deep, printed in the refusal's message,
// overflowed the stack.)
std::size_t too_deep_at(const std::string& text) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxInputDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

// nlohmann's DOM builder, which also keeps the key path of the value being read, so that
// a parse error (a syntax error, or a number beyond a double such as 1e999, which
// nlohmann's json::parse throws as an out_of_range without a place) names where it is.
class PlacedSax : public nlohmann::detail::json_sax_dom_parser<json> {
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  struct Frame {
    bool array;
    std::string key;        // object: the key whose value is being read ("" between)
    std::size_t items = 0;  // array: values begun so far
  };

 public:
  explicit PlacedSax(json& root) : Base(root, false) {}

  bool null() { begin(); return done(Base::null()); }
  bool boolean(bool v) { begin(); return done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { begin(); return done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { begin(); return done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) { begin(); return done(Base::number_float(v, s)); }
  bool string(string_t& v) { begin(); return done(Base::string(v)); }
  bool binary(binary_t& v) { begin(); return done(Base::binary(v)); }
  bool start_object(std::size_t n) {
    begin();
    frames_.push_back({false, "", 0});
    return Base::start_object(n);
  }
  bool key(string_t& k) {
    frames_.back().key = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return done(Base::end_object());
  }
  bool start_array(std::size_t n) {
    begin();
    frames_.push_back({true, "", 0});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return done(Base::end_array());
  }
  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& ex) {
    error_ = true;
    position_ = position;
    what_ = ex.what();
    return false;
  }

  bool failed() const { return error_; }
  /// nlohmann's position is the count of bytes read, the offending one included.
  std::size_t offset() const { return position_ == 0 ? 0 : position_ - 1; }
  const std::string& what() const { return what_; }
  /// Key path of the value being read when the error came ("" at the top).
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.array) {
        // the value being read: a container begun (not last), or the next item
        const std::size_t index = last ? f.items : (f.items == 0 ? 0 : f.items - 1);
        p += "[" + std::to_string(index) + "]";
      } else if (!f.key.empty() || !last) {
        const std::string k = Reader::shown_key(f.key);
        p += p.empty() ? k : "." + k;
      }
    }
    return p;
  }

 private:
  void begin() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().items;
  }
  // a value read whole: its object's key no longer names what is being read
  bool done(bool ok) {
    if (!frames_.empty() && !frames_.back().array) frames_.back().key.clear();
    return ok;
  }
  std::vector<Frame> frames_;
  bool error_ = false;
  std::size_t position_ = 0;
  std::string what_;
};

// The document: at most kMaxInputBytes and kMaxInputDepth, valid JSON, every number a
// finite double; else an InputError "FILE: byte N (line L, column C)[, key PATH]: ...".
json parse_document(const std::string& text, const std::string& file) {
  if (text.size() > kMaxInputBytes)
    throw InputError(file + ": " + place(text, kMaxInputBytes) + ": expected a plant input of at most " +
                     std::to_string(kMaxInputBytes) + " bytes, got " + std::to_string(text.size()));
  const std::size_t deep = too_deep_at(text);
  if (deep != std::string::npos)
    throw InputError(file + ": " + place(text, deep) + ": expected arrays and objects nested at most " +
                     std::to_string(kMaxInputDepth) + " deep, got deeper");
  json doc;
  PlacedSax sax(doc);
  const bool ok = json::sax_parse(text, &sax);
  if (!ok || sax.failed()) {
    const std::string key = sax.path();
    std::string what = sax.what();
    const std::size_t brk = what.find("] ");  // "[json.exception.parse_error.101] ..."
    if (what.rfind("[json.exception.", 0) == 0 && brk != std::string::npos) what = what.substr(brk + 2);
    const std::size_t at = what.find(": ");  // "parse error at line 1, column 2: ..." (given above)
    if (what.rfind("parse error at line ", 0) == 0 && at != std::string::npos) what = what.substr(at + 2);
    what = printable(what);
    if (what.size() > Reader::kShownMax)  // "last read: '<a whole long string>'"
      what = what.substr(0, Reader::kShownMax - 40) + "... (" + std::to_string(what.size()) + " characters)";
    throw InputError(file + ": " + place(text, sax.offset()) + (key.empty() ? "" : ", key " + key) +
                     ": expected valid JSON with finite numbers, got " + what);
  }
  return doc;
}

}  // namespace

PlantInput parse_plant_input_text(const std::string& text, const std::string& file_label) {
  const json doc = parse_document(text, file_label);
  const Reader r(file_label);
  r.object(doc, "", {"scenario", "seed", "cycle_s", "max_duration_s", "vehicle", "train", "track",
                     "driver", "sensors", "switches"});
  PlantInput in;
  in.scenario = r.string(doc, "", "scenario");
  in.seed = r.integer(doc, "", "seed", std::numeric_limits<std::int64_t>::min(),
                      std::numeric_limits<std::int64_t>::max());
  in.cycle_s = r.number(doc, "", "cycle_s", 1e-6, 1.0);
  in.max_duration_s = r.number(doc, "", "max_duration_s", 0.0, 1e7, true);

  // vehicle
  const json& v = r.sub(doc, "", "vehicle",
                        {"name", "model", "mass_kg", "wheelsets", "davis", "traction", "brake", "contact",
                         "min_curve_radius_m", "full3d"});
  in.vehicle.name = r.string(v, "vehicle", "name");
  if (v.contains("model")) {  // optional: "longitudinal" (default) or "full3d"
    const std::string model = r.string(v, "vehicle", "model");
    if (model == "full3d") in.vehicle_model = VehicleModelKind::kFull3d;
    else if (model != "longitudinal") r.fail("vehicle.model", "\"longitudinal\" or \"full3d\"", &v["model"]);
  }
  in.vehicle.mass_kg = r.number(v, "vehicle", "mass_kg", 0.0, kInf, true);
  const json& ws = r.array(v, "vehicle", "wheelsets", 1, 64);
  for (std::size_t i = 0; i < ws.size(); ++i) {
    std::string p = "vehicle.wheelsets[" + std::to_string(i) + "]";
    r.object(ws[i], p, {"wheel_diameter_m", "inertia_kgm2", "powered", "braked"});
    WheelsetParams w;
    w.wheel_diameter_m = r.number(ws[i], p, "wheel_diameter_m", 0.1, 3.0);
    w.inertia_kgm2 = r.number(ws[i], p, "inertia_kgm2", 0.0, kInf, true);
    w.powered = r.boolean(ws[i], p, "powered");
    w.braked = r.boolean(ws[i], p, "braked");
    in.vehicle.wheelsets.push_back(w);
  }
  in.vehicle.davis = read_davis(r, v, "vehicle", "davis");
  {
    const std::string tp = "vehicle.traction";
    const json& tr = r.sub(v, "vehicle", "traction",
                           {"max_torque_per_axle_Nm", "max_power_per_axle_W", "torque_time_constant_s",
                            "motor_inertia_kgm2", "gear_ratio", "anti_slip"});
    TractionParams& T = in.vehicle.traction;
    T.max_torque_per_axle_Nm = r.number(tr, tp, "max_torque_per_axle_Nm", 0.0, kInf);
    T.max_power_per_axle_W = r.number(tr, tp, "max_power_per_axle_W", 0.0, kInf);
    T.torque_time_constant_s = r.number(tr, tp, "torque_time_constant_s", 1e-3, 100.0);
    T.motor_inertia_kgm2 = r.number(tr, tp, "motor_inertia_kgm2", 0.0, kInf);
    T.gear_ratio = r.number(tr, tp, "gear_ratio", 0.0, 100.0, true);
    const std::string ap = tp + ".anti_slip";
    const json& as = r.sub(tr, tp, "anti_slip",
                           {"control_period_s", "slip_threshold_min_mps", "slip_threshold_fraction",
                            "accel_threshold_mps2", "ref_accel_max_mps2", "torque_reduced_fraction",
                            "torque_ramp_per_s"});
    AntiSlipParams& A = T.anti_slip;
    A.control_period_s = r.number(as, ap, "control_period_s", 1e-4, 1.0);
    A.slip_threshold_min_mps = r.number(as, ap, "slip_threshold_min_mps", 0.0, 50.0);
    A.slip_threshold_fraction = r.number(as, ap, "slip_threshold_fraction", 0.0, 1.0);
    A.accel_threshold_mps2 = r.number(as, ap, "accel_threshold_mps2", 0.0, 100.0, true);
    A.ref_accel_max_mps2 = r.number(as, ap, "ref_accel_max_mps2", 0.0, 20.0, true);
    A.torque_reduced_fraction = r.number(as, ap, "torque_reduced_fraction", 0.0, 1.0);
    A.torque_ramp_per_s = r.number(as, ap, "torque_ramp_per_s", 0.0, 100.0, true);
  }
  {
    const std::string bp = "vehicle.brake";
    const json& br = r.sub(
        v, "vehicle", "brake",
        {"service_pressure_Pa", "emergency_pressure_Pa", "distributor_fill_time_constant_s",
         "distributor_empty_time_constant_s", "evr_time_constant_s", "evs_time_constant_s",
         "cylinder_fill_time_constant_s", "cylinder_vent_time_constant_s",
         "clamp_force_per_pressure_N_per_Pa", "friction_radius_m", "pad_mu", "pad_mu_speed_a_s_per_m",
         "pad_mu_speed_b_s_per_m", "wsp"});
    BrakeParams& B = in.vehicle.brake;
    B.service_pressure_Pa = r.number(br, bp, "service_pressure_Pa", 0.0, 2e6);
    B.emergency_pressure_Pa = r.number(br, bp, "emergency_pressure_Pa", 0.0, 2e6);
    B.distributor_fill_time_constant_s = r.number(br, bp, "distributor_fill_time_constant_s", 1e-3, 100.0);
    B.distributor_empty_time_constant_s = r.number(br, bp, "distributor_empty_time_constant_s", 1e-3, 100.0);
    B.evr_time_constant_s = r.number(br, bp, "evr_time_constant_s", 1e-4, 10.0);
    B.evs_time_constant_s = r.number(br, bp, "evs_time_constant_s", 1e-4, 10.0);
    B.cylinder_fill_time_constant_s = r.number(br, bp, "cylinder_fill_time_constant_s", 1e-3, 100.0);
    B.cylinder_vent_time_constant_s = r.number(br, bp, "cylinder_vent_time_constant_s", 1e-3, 100.0);
    B.clamp_force_per_pressure_N_per_Pa = r.number(br, bp, "clamp_force_per_pressure_N_per_Pa", 0.0, 100.0);
    B.friction_radius_m = r.number(br, bp, "friction_radius_m", 0.0, 2.0, true);
    B.pad_mu = r.number(br, bp, "pad_mu", 0.0, 1.0);
    B.pad_mu_speed_a_s_per_m = r.number(br, bp, "pad_mu_speed_a_s_per_m", 0.0, 10.0);
    B.pad_mu_speed_b_s_per_m = r.number(br, bp, "pad_mu_speed_b_s_per_m", 0.0, 10.0);
    const std::string wp = bp + ".wsp";
    const json& w = r.sub(br, bp, "wsp",
                          {"control_period_s", "min_speed_mps", "slip_threshold_min_mps",
                           "slip_threshold_fraction", "decel_threshold_mps2", "accel_threshold_mps2",
                           "ref_decel_max_mps2", "ref_accel_max_mps2", "release_period_s",
                           "release_min_duration_s", "release_max_duration_s", "release_end_accel_mps2"});
    WspParams& W = B.wsp;
    W.control_period_s = r.number(w, wp, "control_period_s", 1e-4, 1.0);
    W.min_speed_mps = r.number(w, wp, "min_speed_mps", 0.0, 50.0);
    W.slip_threshold_min_mps = r.number(w, wp, "slip_threshold_min_mps", 0.0, 50.0);
    W.slip_threshold_fraction = r.number(w, wp, "slip_threshold_fraction", 0.0, 1.0);
    W.decel_threshold_mps2 = r.number(w, wp, "decel_threshold_mps2", 0.0, 100.0, true);
    W.accel_threshold_mps2 = r.number(w, wp, "accel_threshold_mps2", 0.0, 100.0, true);
    W.ref_decel_max_mps2 = r.number(w, wp, "ref_decel_max_mps2", 0.0, 20.0, true);
    W.ref_accel_max_mps2 = r.number(w, wp, "ref_accel_max_mps2", 0.0, 20.0, true);
    W.release_period_s = r.number(w, wp, "release_period_s", 0.0, 1000.0, true);
    W.release_min_duration_s = r.number(w, wp, "release_min_duration_s", 0.0, 100.0);
    W.release_max_duration_s = r.number(w, wp, "release_max_duration_s", 0.0, 100.0);
    if (W.release_max_duration_s < W.release_min_duration_s)
      r.fail(wp + ".release_max_duration_s", "a number >= release_min_duration_s", &w["release_max_duration_s"]);
    W.release_end_accel_mps2 = r.number(w, wp, "release_end_accel_mps2", 0.0, 100.0);
  }
  const json& c = r.sub(v, "vehicle", "contact",
                        {"law", "kA", "kS", "A", "B_s_per_m", "creep_stiffness_N", "v_reg_mps"});
  const std::string law = r.string(c, "vehicle.contact", "law");
  if (law != "polach") r.fail("vehicle.contact.law", "\"polach\"", &c["law"]);
  in.vehicle.contact.kA = r.number(c, "vehicle.contact", "kA", 0.0, kInf, true);
  in.vehicle.contact.kS = r.number(c, "vehicle.contact", "kS", 0.0, kInf, true);
  in.vehicle.contact.A = r.number(c, "vehicle.contact", "A", 0.0, 1.0);
  in.vehicle.contact.B_s_per_m = r.number(c, "vehicle.contact", "B_s_per_m", 0.0, kInf);
  in.vehicle.contact.creep_stiffness_N = r.number(c, "vehicle.contact", "creep_stiffness_N", 0.0, kInf, true);
  in.vehicle.contact.v_reg_mps = r.number(c, "vehicle.contact", "v_reg_mps", 1e-4, 10.0);
  if (v.contains("min_curve_radius_m"))
    in.vehicle.min_curve_radius_m = r.number(v, "vehicle", "min_curve_radius_m", 1.0, 1e5);
  if (v.contains("full3d")) read_vehicle3d(r, v, in.vehicle3d);
  if (in.vehicle_model == VehicleModelKind::kFull3d) {
    if (in.vehicle.wheelsets.size() != 4)
      r.fail("vehicle.wheelsets", "4 wheelsets with vehicle.model full3d (Bo-Bo)", &v["wheelsets"]);
    const double m_bogies = in.vehicle.mass_kg - in.vehicle3d.carbody_mass_kg - 4.0 * in.vehicle3d.wheelset_mass_kg;
    if (!(m_bogies > 0.0))
      r.fail("vehicle.mass_kg", "a mass above vehicle.full3d.carbody_mass_kg + 4 wheelset_mass_kg (the bogies weigh the rest)",
             &v["mass_kg"]);
  }

  // train
  const json& t = r.sub(doc, "", "train",
                        {"trailing_mass_kg", "trailing_davis", "trailing_brake_decel_mps2"});
  in.train.trailing_mass_kg = r.number(t, "train", "trailing_mass_kg", 0.0, kInf);
  in.train.trailing_davis = read_davis(r, t, "train", "trailing_davis");
  in.train.trailing_brake_decel_mps2 = r.number(t, "train", "trailing_brake_decel_mps2", 0.0, 20.0);

  // track
  const json& k = r.sub(doc, "", "track", {"length_m", "gradient", "adhesion", "balises",
                                           "radar_surface", "gnss_available", "horizontal", "vertical",
                                           "irregularities"});
  in.track.length_m = r.number(k, "track", "length_m", 0.0, 1e7, true);
  if (k.contains("vertical") && k.contains("gradient"))
    r.fail("track.gradient", "no gradient zones with track.vertical (one vertical profile)", &k["gradient"]);
  if (!k.contains("vertical"))
    in.track.gradient = read_zones<GradientZone>(
        r, k, "track", "gradient", "permille",
        [&](const json& z, const std::string& p, GradientZone& out) {
          out.permille = r.number(z, p, "permille", -100.0, 100.0);
        });
  in.track.adhesion = read_adhesion_zones(r, k, "track");
  for (std::size_t i = 0; i < in.track.adhesion.size(); ++i)  // the law needs a state per wheelset
    if (in.track.adhesion[i].model == AdhesionModel::kHysteretic && in.vehicle_model != VehicleModelKind::kFull3d)
      r.fail("track.adhesion[" + std::to_string(i) + "].model",
             "\"polach\" or \"energy\" (\"hysteretic\" needs vehicle.model full3d)", &k["adhesion"][i]["model"]);
  read_track_sensor_maps(r, k, in.track);
  read_track_geometry(r, k, in.track);
  in.track.limits.min_radius_m = in.vehicle.min_curve_radius_m;
  // The gradient zones accept +-100 permille (longitudinal model); track.vertical the
  // geometry's default limit (40 permille).
  if (in.track.vertical.empty()) in.track.limits.max_gradient_permille = 100.0;
  check_track_geometry(r.file(), in.track);

  // driver
  const json& d = r.sub(doc, "", "driver", {"initial_speed_mps", "initial_position_m", "phases"});
  in.driver.initial_speed_mps = r.number(d, "driver", "initial_speed_mps", -150.0, 150.0);
  if (d.contains("initial_position_m"))  // optional: a track position on the track
    in.driver.initial_position_m = r.number(d, "driver", "initial_position_m", 0.0, in.track.length_m);
  const json& ph = r.array(d, "driver", "phases", 1, 10000);
  for (std::size_t i = 0; i < ph.size(); ++i)
    in.driver.phases.push_back(read_phase(r, ph[i], "driver.phases[" + std::to_string(i) + "]"));

  // sensors
  const json& s = r.sub(doc, "", "sensors", {"tachometers", "imu", "can", "radar", "btm", "gnss", "faults"});
  const json& ta = r.array(s, "sensors", "tachometers", 0, 16);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    std::string p = "sensors.tachometers[" + std::to_string(i) + "]";
    r.object(ta[i], p, {"wheelset", "pulses_per_rev", "tooth_error_sigma_rad", "tooth_error_max_rad"});
    TachometerParams tp;
    tp.wheelset = static_cast<int>(
        r.integer(ta[i], p, "wheelset", 0, static_cast<std::int64_t>(in.vehicle.wheelsets.size()) - 1));
    tp.pulses_per_rev = static_cast<int>(r.integer(ta[i], p, "pulses_per_rev", 1, 100000));
    if (ta[i].contains("tooth_error_sigma_rad"))
      tp.tooth_error_sigma_rad = r.number(ta[i], p, "tooth_error_sigma_rad", 0.0, 0.1);
    if (ta[i].contains("tooth_error_max_rad"))
      tp.tooth_error_max_rad = r.number(ta[i], p, "tooth_error_max_rad", 0.0, 0.1);
    in.tachometers.push_back(tp);
  }
  const json& im = r.sub(s, "sensors", "imu",
                         {"rate_hz", "lever_arm_m", "mounting_rpy_rad", "latency_s",
                          "accel_noise_density_mps2_per_rthz", "accel_bias_mps2",
                          "accel_bias_turn_on_sigma_mps2", "accel_bias_random_walk_mps2_per_rts",
                          "accel_scale_factor", "accel_lsb_mps2", "accel_range_mps2",
                          "gyro_noise_density_rps_per_rthz", "gyro_bias_rps",
                          "gyro_bias_turn_on_sigma_rps", "gyro_bias_random_walk_rps_per_rts",
                          "gyro_scale_factor", "gyro_lsb_rps", "gyro_range_rps"});
  {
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
  const json& cn = r.sub(s, "sensors", "can", {"bitrate_bps", "faults"});
  in.can_bitrate_bps = r.integer(cn, "sensors.can", "bitrate_bps", 10000, 1000000);
  if (cn.contains("faults")) in.can_faults = read_can_faults(r, cn);
  read_radar_btm_gnss(r, s, in);
  if (s.contains("faults")) in.sensor_faults = read_sensor_faults(r, s, in.tachometers.size());

  // switches
  const json& sw = r.sub(doc, "", "switches", {"wsp", "anti_slip"});
  in.wsp_enabled = r.boolean(sw, "switches", "wsp");
  in.anti_slip_enabled = r.boolean(sw, "switches", "anti_slip");
  return in;
}

PlantInput parse_plant_input_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path + ": cannot be opened: " + std::strerror(errno));
  // Read at most kMaxInputBytes + 1 bytes: /dev/zero, /dev/urandom or a pipe that never
  // ends is refused once it is larger than any plant input may be.
  std::string text;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const std::size_t want = std::min(buf.size(), kMaxInputBytes + 1 - text.size());
    const std::size_t n = std::fread(buf.data(), 1, want, f);
    text.append(buf.data(), n);
    if (text.size() > kMaxInputBytes) {
      std::fclose(f);
      throw InputError(path + ": byte " + std::to_string(kMaxInputBytes) + ": expected a plant input of at most " +
                       std::to_string(kMaxInputBytes) + " bytes, got more");
    }
    if (n < want) {
      const int err = errno;
      const bool failed = std::ferror(f) != 0;
      std::fclose(f);
      if (failed)
        throw InputError(path + ": byte " + std::to_string(text.size()) + ": cannot be read: " + std::strerror(err));
      break;
    }
  }
  return parse_plant_input_text(text, path);
}

}  // namespace odosil::plant
