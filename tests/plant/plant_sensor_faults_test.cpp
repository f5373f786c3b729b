// Sensor faults of sensors.faults other than the tachometers' (those are in
// plant_tacho_faults_test.cpp; GNSS outage/dropout in plant_gnss_test.cpp): IMU bias_step
// (by time and by position) and outage, radar dropout and bias_step, BTM missed_balise with
// a probability. References: the fault's definition in docs/interfaces.md ("Sensor faults")
// at constant speed on a frictionless level track (s = v t, specific force (0, 0, g)).
// Statistical bounds: 4 standard errors (a correct model fails one with probability < 1e-4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <odosil_lcm/balise_t.hpp>

#include "plant_test_support.hpp"

namespace odosil::plant::test {
namespace {

constexpr double kG = 9.80665;                    // standard gravity
constexpr long long kImuPeriodNs = 5000000;       // 200 Hz (fixture)

struct ImuSample { long long ts_ns; double v[3]; };

int16_t le16(const odosil_lcm::can_frame_t& c, int i) {
  return static_cast<int16_t>(static_cast<std::uint8_t>(c.data[i]) | (static_cast<std::uint8_t>(c.data[i + 1]) << 8));
}

/// IMU_ACCEL (0x100, 0.001 m/s^2) or IMU_GYRO (0x101, 0.0001 rad/s) readings, with the sample
/// instant: latency 0 and frames shorter than a period, so ts = floor(t / T) * T.
std::vector<ImuSample> imu_samples(const PlantRun& r, int id) {
  const double scale = id == 0x100 ? 0.001 : 0.0001;
  std::vector<ImuSample> out;
  for (const auto& c : r.can) {
    if (c.id != id) continue;
    ImuSample s{};
    s.ts_ns = (c.t_ns / kImuPeriodNs) * kImuPeriodNs;
    for (int a = 0; a < 3; ++a) s.v[a] = scale * le16(c, 2 + 2 * a);
    out.push_back(s);
  }
  return out;
}

nlohmann::json coast(double v, double duration_s) {
  nlohmann::json in = frictionless_input();
  in["driver"]["initial_speed_mps"] = v;
  in["driver"]["phases"] = {{{"mode", "coast"}, {"until", {{"duration_s", duration_s}}}}};
  return in;
}

const double kAccelStep[3] = {0.05, -0.03, 0.02};
const double kGyroStep[3] = {0.002, -0.001, 0.0005};

nlohmann::json bias_step_fault(const char* from_key, double from, const char* until_key, double until) {
  return {{"sensor", "imu"}, {"kind", "bias_step"}, {from_key, from}, {until_key, until},
          {"accel_bias_mps2", {kAccelStep[0], kAccelStep[1], kAccelStep[2]}},
          {"gyro_bias_rps", {kGyroStep[0], kGyroStep[1], kGyroStep[2]}}};
}

TEST(ImuFaults, BiasStepByTimeAddsTheStepFromTheFirstSampleInTheWindowToTheLastOne) {
  // Noise-free IMU: every reading is truth (+ step inside the window), to the frame's LSB.
  nlohmann::json in = coast(10.0, 3.0);
  in["sensors"]["faults"] = {bias_step_fault("from_s", 1.0025, "until_s", 2.0025)};
  const PlantRun r = run(in, "imu_bias_step_time");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double f_true[3] = {0.0, 0.0, kG}, w_true[3] = {0.0, 0.0, 0.0};
  const std::vector<ImuSample> acc = imu_samples(r, 0x100), gyr = imu_samples(r, 0x101);
  // samples at 5 ms .. 3 s; the one at 3 s ends its frame after the last tick: 599 frames
  ASSERT_EQ(acc.size(), 599U);
  ASSERT_EQ(gyr.size(), 599U);
  int stepped = 0;
  for (std::size_t k = 0; k < acc.size(); ++k) {
    const bool in_window = acc[k].ts_ns >= 1005000000LL && acc[k].ts_ns <= 2000000000LL;  // 1.005 .. 2.000 s
    stepped += in_window;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(acc[k].v[a], f_true[a] + (in_window ? kAccelStep[a] : 0.0), 0.0005 + 1e-9) << "t " << acc[k].ts_ns << " axis " << a;
      EXPECT_NEAR(gyr[k].v[a], w_true[a] + (in_window ? kGyroStep[a] : 0.0), 0.00005 + 1e-9) << "t " << gyr[k].ts_ns << " axis " << a;
    }
  }
  EXPECT_EQ(stepped, 200);
}

TEST(ImuFaults, BiasStepByPositionChangesTheMeanByTheStepWithinItsStandardError) {
  // White noise of the defaults (ASM330LHH: 5.5e-4 m/s^2/sqrt(Hz), 6.5e-5 rad/s/sqrt(Hz));
  // window 50..150 m = 5..15 s at 10 m/s: mean inside - mean outside = step, within 4 SE.
  nlohmann::json in = coast(10.0, 20.0);
  in["sensors"]["imu"]["accel_noise_density_mps2_per_rthz"] = 5.5e-4;
  in["sensors"]["imu"]["gyro_noise_density_rps_per_rthz"] = 6.5e-5;
  in["sensors"]["faults"] = {bias_step_fault("from_m", 50.0, "until_m", 150.0)};
  const PlantRun r = run(in, "imu_bias_step_position");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  for (int id : {0x100, 0x101}) {
    const std::vector<ImuSample> s = imu_samples(r, id);
    for (int a = 0; a < 3; ++a) {
      double si = 0, si2 = 0, so = 0, so2 = 0;
      int ni = 0, no = 0;
      for (const ImuSample& x : s) {
        const double t = static_cast<double>(x.ts_ns) * 1e-9;
        if (t > 5.0 + 0.01 && t < 15.0 - 0.01) {
          si += x.v[a]; si2 += x.v[a] * x.v[a]; ++ni;
        } else if (t < 5.0 - 0.01 || t > 15.0 + 0.01) {
          so += x.v[a]; so2 += x.v[a] * x.v[a]; ++no;
        }
      }
      ASSERT_GT(ni, 1900);
      ASSERT_GT(no, 1900);
      const double mi = si / ni, mo = so / no;
      const double vi = si2 / ni - mi * mi, vo = so2 / no - mo * mo;
      const double se = std::sqrt(vi / ni + vo / no);
      const double step = id == 0x100 ? kAccelStep[a] : kGyroStep[a];
      EXPECT_NEAR(mi - mo, step, 4.0 * se) << (id == 0x100 ? "accel" : "gyro") << " axis " << a;
      // the noise level is that of the configured density (sigma = N sqrt(rate)), unchanged by the step
      const double sigma = (id == 0x100 ? 5.5e-4 : 6.5e-5) * std::sqrt(200.0);
      const double q = id == 0x100 ? 0.001 : 0.0001;  // frame LSB: + q^2/12
      EXPECT_NEAR(std::sqrt(vi), std::sqrt(sigma * sigma + q * q / 12.0), 0.1 * sigma);
    }
  }
}

TEST(ImuFaults, OutageSendsNoAccelOrGyroFramesInItsWindowOnly) {
  nlohmann::json in = coast(10.0, 4.0);
  in["sensors"]["faults"] = {{{"sensor", "imu"}, {"kind", "outage"}, {"from_s", 1.0025}, {"until_s", 3.0025}}};
  const PlantRun r = run(in, "imu_outage");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  for (int id : {0x100, 0x101}) {
    const std::vector<ImuSample> s = imu_samples(r, id);
    for (const ImuSample& x : s) EXPECT_FALSE(x.ts_ns > 1000000000LL && x.ts_ns <= 3000000000LL) << x.ts_ns;
    // 200 Hz: samples at 5 ms .. 4 s, the last one's frame ends after the last tick (799),
    // less the 400 samples of the window (1.005 .. 3.000 s)
    EXPECT_EQ(s.size(), 799U - 400U);
  }
}

// --- radar ---------------------------------------------------------------------------

struct RadarFrame { long long t_ns; bool valid; double speed_kmh; };
std::vector<RadarFrame> radar_frames(const PlantRun& r) {
  std::vector<RadarFrame> out;
  for (const auto& c : r.can) {
    if (c.id != 0x110) continue;
    const auto b = [&](int i) { return static_cast<unsigned>(static_cast<std::uint8_t>(c.data[i])); };
    out.push_back({c.t_ns, (b(4) & 0x04U) != 0, 0.01 * static_cast<double>(b(2) | (b(3) << 8))});
  }
  return out;
}
nlohmann::json radar_coast(double v, double duration_s) {
  nlohmann::json in = coast(v, duration_s);
  in["sensors"]["radar"] = {{"rate_hz", 50.0}, {"beam_angle_rad", M_PI / 4.0}, {"mounting_pitch_error_rad", 0.0},
                            {"dual_beam", false}, {"noise_floor_mps", 0.0}, {"noise_fraction", 0.0},
                            {"min_speed_mps", 0.5}, {"latency_s", 0.0031}};
  return in;
}
double radar_sample_s(const RadarFrame& f) { return std::floor((static_cast<double>(f.t_ns) * 1e-9 - 0.0031) * 50.0 + 0.5) / 50.0; }

TEST(RadarFaults, DropoutFaultMarksTheConfiguredFractionOfFramesInvalidInsideItsWindow) {
  const double p = 0.4;
  nlohmann::json in = radar_coast(20.0, 40.0);
  in["sensors"]["faults"] = {{{"sensor", "radar"}, {"kind", "dropout"}, {"from_s", 10.01}, {"until_s", 30.01}, {"probability", p}}};
  const PlantRun r = run(in, "radar_dropout_fault");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int n = 0, invalid = 0;
  for (const RadarFrame& x : radar_frames(r)) {
    const double t = radar_sample_s(x);
    if (t > 10.01 && t < 30.01) {
      ++n;
      invalid += !x.valid;
    } else {
      EXPECT_TRUE(x.valid) << "ballast, no fault: never invalid (t " << t << ")";
    }
  }
  ASSERT_EQ(n, 1000);
  EXPECT_NEAR(static_cast<double>(invalid) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
}

TEST(RadarFaults, BiasStepScalesTheReadingByOnePlusScaleErrorInsideItsWindow) {
  const double v = 30.0, k = 0.02;
  nlohmann::json in = radar_coast(v, 6.0);
  in["sensors"]["faults"] = {{{"sensor", "radar"}, {"kind", "bias_step"}, {"from_m", 60.0}, {"until_m", 120.0}, {"scale_error", k}}};
  const PlantRun r = run(in, "radar_bias_step");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int stepped = 0;
  for (const RadarFrame& x : radar_frames(r)) {
    const double s = v * radar_sample_s(x);
    ASSERT_TRUE(x.valid);
    if (s > 60.1 && s < 119.9) {
      ++stepped;
      EXPECT_NEAR(x.speed_kmh, v * 3.6 * (1.0 + k), 0.0051);
    } else if (s < 59.9 || s > 120.1) {
      EXPECT_NEAR(x.speed_kmh, v * 3.6, 0.0051);
    }
  }
  EXPECT_GE(stepped, 98);  // 2 s at 50 Hz
}

// --- BTM -----------------------------------------------------------------------------

TEST(BtmFaults, MissedBaliseProbabilityFollowsTheBinomialLaw) {
  const double v = 25.0, p = 0.5;
  nlohmann::json in = coast(v, 90.0);
  nlohmann::json bl = nlohmann::json::array();
  for (int i = 1; i <= 100; ++i) bl.push_back({{"position_m", 20.0 * i}, {"group_id", i}, {"accuracy_m", 1.0}});
  in["track"]["balises"] = bl;
  in["sensors"]["faults"] = {{{"sensor", "btm"}, {"kind", "missed_balise"}, {"from_s", 0.0}, {"until_s", 100.0}, {"probability", p}}};
  const PlantRun r = run(in, "btm_missed_p");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int passages = 0, frames = 0, not_sent = 0;
  for (const auto& e : r.events)
    if (e.channel == "ODOSIL_BALISE") {
      odosil_lcm::balise_t b{};
      b.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
      ++passages;
      not_sent += !b.frame_sent;
    }
  for (const auto& c : r.can) frames += c.id == 0x120;
  ASSERT_EQ(passages, 100);  // the passage is truth: always published
  EXPECT_EQ(frames + not_sent, 100);
  EXPECT_NEAR(static_cast<double>(not_sent) / passages, p, 4.0 * std::sqrt(p * (1 - p) / passages));
}

}  // namespace
}  // namespace odosil::plant::test
