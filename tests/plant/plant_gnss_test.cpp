// GNSS receiver (gnss.hpp) against closed-form references at constant speed (s = v t on a
// frictionless level track): position and speed errors have the configured 1-sigma and
// the Gauss-Markov correlation of their definition, no fix in a tunnel zone, one frame per
// period at k*T + latency + the frame's own bus time, alive counter and CRC-8/SAE-J1850
// (recomputed here bit by bit from the standard's definition, not with the plant's table).
//
// Statistical bounds are 4 standard errors: a correct model fails one of them with a
// probability below 1e-4 per check (normal approximation); the seed is fixed, so a result
// is reproducible.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "plant_test_support.hpp"

namespace odosil::plant::test {
namespace {

constexpr std::int64_t kFrameNs = 216000;  // 108 bits at 500 kbit/s (8-byte classic frame)

struct GnssFrame {
  long long t_ns;
  std::uint8_t b[8];
  bool valid() const { return (b[1] & 0x10U) != 0; }
  int counter() const { return b[1] & 0x0F; }
  int direction() const { return (b[1] >> 5) & 0x03; }
  double position_m() const {
    const std::uint32_t u = static_cast<std::uint32_t>(b[2]) | (static_cast<std::uint32_t>(b[3]) << 8) |
                            (static_cast<std::uint32_t>(b[4]) << 16) | (static_cast<std::uint32_t>(b[5]) << 24);
    return 0.01 * static_cast<double>(static_cast<std::int32_t>(u));
  }
  double speed_kmh() const { return 0.1 * static_cast<double>((b[6] | (b[7] << 8)) & 0x0FFF); }
  int accuracy_m() const { return b[7] >> 4; }
};

std::vector<GnssFrame> gnss_frames(const PlantRun& r) {
  std::vector<GnssFrame> out;
  for (const auto& c : r.can) {
    if (c.id != 0x130) continue;
    GnssFrame f{};
    f.t_ns = c.t_ns;
    for (int i = 0; i < 8; ++i) f.b[i] = static_cast<std::uint8_t>(c.data[i]);
    out.push_back(f);
  }
  return out;
}

// CRC-8/SAE-J1850 from its definition: polynomial x^8 + x^4 + x^3 + x^2 + 1 (0x1D), MSB
// first, initial value 0xFF, final XOR 0xFF.
std::uint8_t crc8_reference(const std::uint8_t* d, std::size_t n) {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= d[i];
    for (int k = 0; k < 8; ++k) crc = (crc & 0x80U) ? static_cast<std::uint8_t>((crc << 1) ^ 0x1DU) : static_cast<std::uint8_t>(crc << 1);
  }
  return static_cast<std::uint8_t>(crc ^ 0xFFU);
}

// A latency that never lands a GNSS frame on an IMU sample instant (multiples of 5 ms).
constexpr double kLatency = 0.0523;

nlohmann::json gnss_run(double v, double duration_s, double rate_hz, double sigma_m, double tau_s, double speed_sigma) {
  nlohmann::json in = frictionless_input();
  in["driver"]["initial_speed_mps"] = v;
  in["driver"]["phases"] = {{{"mode", "coast"}, {"until", {{"duration_s", duration_s}}}}};
  in["sensors"]["gnss"] = {{"rate_hz", rate_hz}, {"position_sigma_m", sigma_m}, {"position_correlation_time_s", tau_s},
                           {"speed_sigma_mps", speed_sigma}, {"latency_s", kLatency}};
  return in;
}

/// Sample instant of a frame: k*T, k = round((t_ns - latency - frame time) / T).
double sample_time_s(const GnssFrame& f, double rate_hz) {
  const double k = std::nearbyint((static_cast<double>(f.t_ns - kFrameNs) * 1e-9 - kLatency) * rate_hz);
  return k / rate_hz;
}

TEST(Gnss, PositionAndSpeedErrorsHaveTheConfiguredSigmaAndZeroMean) {
  // Correlation time far below the period: independent errors (a = exp(-T/tau) ~ 0).
  const double v = 20.0, rate = 10.0, sigma = 2.0, speed_sigma = 0.3;
  const PlantRun r = run(gnss_run(v, 200.0, rate, sigma, 1e-3, speed_sigma), "gnss_sigma");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<GnssFrame> f = gnss_frames(r);
  ASSERT_GE(f.size(), 1900U);
  double sp = 0, sp2 = 0, sv = 0, sv2 = 0;
  for (const GnssFrame& x : f) {
    ASSERT_TRUE(x.valid());
    EXPECT_EQ(x.direction(), 1);   // moving towards A
    EXPECT_EQ(x.accuracy_m(), 2);  // 1-sigma accuracy, 1 m steps rounded up
    const double e = x.position_m() - v * sample_time_s(x, rate);
    const double ev = x.speed_kmh() / 3.6 - v;
    sp += e; sp2 += e * e; sv += ev; sv2 += ev * ev;
  }
  const double n = static_cast<double>(f.size());
  const double mp = sp / n, sdp = std::sqrt(sp2 / n - mp * mp);
  const double mv = sv / n, sdv = std::sqrt(sv2 / n - mv * mv);
  // Quantisation adds q^2/12 to the variance (0.01 m and 0.1 km/h steps).
  const double qp = 0.01, qv = 0.1 / 3.6;
  const double ep = std::sqrt(sigma * sigma + qp * qp / 12.0), ev = std::sqrt(speed_sigma * speed_sigma + qv * qv / 12.0);
  EXPECT_NEAR(mp, 0.0, 4.0 * ep / std::sqrt(n));
  EXPECT_NEAR(sdp, ep, 4.0 * ep / std::sqrt(2.0 * n));  // standard error of a sample sd
  EXPECT_NEAR(mv, 0.0, 4.0 * ev / std::sqrt(n));
  EXPECT_NEAR(sdv, ev, 4.0 * ev / std::sqrt(2.0 * n));
}

TEST(Gnss, PositionErrorIsFirstOrderGaussMarkovWithTheConfiguredCorrelationTime) {
  // e_k = a e_{k-1} + sigma sqrt(1 - a^2) w_k, a = exp(-T / tau). T / tau = 1/2 (a = 0.61)
  // and n = 20000: the least-squares AR(1) coefficient has a standard error of
  // sqrt((1 - a^2) / n) = 0.0056, so 4 SE resolve tau to about 7 %; the stationary sd of e is
  // sigma, with a standard error of sigma sqrt((1 + a^2) / (2 n (1 - a^2))) (0.7 %).
  const double v = 20.0, rate = 50.0, sigma = 3.0, tau = 0.04;
  const PlantRun r = run(gnss_run(v, 401.0, rate, sigma, tau, 0.05), "gnss_markov");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<GnssFrame> f = gnss_frames(r);
  ASSERT_GE(f.size(), 20000U);
  std::vector<double> e;
  for (const GnssFrame& x : f) e.push_back(x.position_m() - v * sample_time_s(x, rate));
  double sxy = 0, sxx = 0, s2 = 0;
  for (std::size_t k = 1; k < e.size(); ++k) { sxy += e[k] * e[k - 1]; sxx += e[k - 1] * e[k - 1]; }
  for (double x : e) s2 += x * x;
  const double a_hat = sxy / sxx, a = std::exp(-1.0 / (rate * tau)), n = static_cast<double>(e.size());
  EXPECT_NEAR(a_hat, a, 4.0 * std::sqrt((1.0 - a * a) / n));
  EXPECT_NEAR(std::sqrt(s2 / n), sigma, 4.0 * sigma * std::sqrt((1.0 + a * a) / (2.0 * n * (1.0 - a * a))));
}

TEST(Gnss, NoFixInsideATunnelZoneAndAFixAgainAfterIt) {
  const double v = 25.0, rate = 5.0;  // tunnel 300..800 m = 12..32 s
  nlohmann::json in = gnss_run(v, 50.0, rate, 1.0, 30.0, 0.05);
  in["track"]["gnss_available"] = {{{"from_m", 0.0}, {"available", true}},
                                   {{"from_m", 300.0}, {"available", false}},
                                   {{"from_m", 800.0}, {"available", true}}};
  const PlantRun r = run(in, "gnss_tunnel");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int inside = 0, outside = 0;
  for (const GnssFrame& x : gnss_frames(r)) {
    const double s = v * sample_time_s(x, rate);
    if (s > 300.0 && s < 800.0) {
      ++inside;
      EXPECT_FALSE(x.valid()) << "a fix in the tunnel at s = " << s;
      for (int i = 2; i < 8; ++i) EXPECT_EQ(x.b[i], 0) << "no-fix fields are 0 (DBC comment)";
      EXPECT_EQ(x.direction(), 0);
    } else if (s < 299.0 || s > 801.0) {
      ++outside;
      EXPECT_TRUE(x.valid()) << "no fix in the open at s = " << s;
    }
  }
  EXPECT_EQ(inside, 99);   // samples at 12.2 .. 31.8 s: the receiver keeps sending frames
  EXPECT_GE(outside, 148);
}

TEST(Gnss, OneFramePerPeriodAtSampleTimePlusLatencyPlusFrameTime) {
  const double rate = 4.0;
  const PlantRun r = run(gnss_run(15.0, 20.0, rate, 2.0, 60.0, 0.05), "gnss_rate");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<GnssFrame> f = gnss_frames(r);
  // Samples at k/4 s; a frame ready after the run's last tick (20 s) is not sent: k = 1..79.
  ASSERT_EQ(f.size(), 79U);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const long long expected = static_cast<long long>(k + 1) * 250000000LL + 52300000LL + kFrameNs;
    EXPECT_EQ(f[k].t_ns, expected) << "frame " << k;
  }
}

TEST(Gnss, AliveCounterCountsModulo16AndTheE2eCrcMatchesTheStandardsDefinition) {
  const PlantRun r = run(gnss_run(15.0, 10.0, 10.0, 2.0, 60.0, 0.05), "gnss_e2e");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<GnssFrame> f = gnss_frames(r);
  ASSERT_GE(f.size(), 90U);
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(f[k].counter(), static_cast<int>(k % 16)) << "frame " << k;
    const std::uint8_t buf[9] = {0x30, 0x01, f[k].b[1], f[k].b[2], f[k].b[3], f[k].b[4], f[k].b[5], f[k].b[6], f[k].b[7]};
    EXPECT_EQ(f[k].b[0], crc8_reference(buf, 9)) << "frame " << k;  // data ID 0x0130, low byte first
  }
}

TEST(GnssFaults, OutageSendsNoFramesAndDropoutMarksTheConfiguredFractionInvalid) {
  const double v = 20.0, rate = 10.0, p = 0.3;
  nlohmann::json in = gnss_run(v, 120.0, rate, 1.0, 30.0, 0.05);
  in["sensors"]["faults"] = {
      {{"sensor", "gnss"}, {"kind", "outage"}, {"from_s", 5.05}, {"until_s", 15.05}},
      {{"sensor", "gnss"}, {"kind", "dropout"}, {"from_m", 400.0}, {"until_m", 2400.0}, {"probability", p}}};
  const PlantRun r = run(in, "gnss_faults");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int window = 0, invalid = 0;
  for (const GnssFrame& x : gnss_frames(r)) {
    const double ts = sample_time_s(x, rate);
    EXPECT_FALSE(ts > 5.0 && ts < 15.1) << "a frame in the outage at " << ts;
    const double s = v * ts;
    if (s > 400.5 && s < 2399.5) {
      ++window;
      invalid += !x.valid();
    } else if (s < 399.5 || s > 2400.5) {
      EXPECT_TRUE(x.valid());
    }
  }
  ASSERT_GE(window, 990);
  const double frac = static_cast<double>(invalid) / window;
  EXPECT_NEAR(frac, p, 4.0 * std::sqrt(p * (1 - p) / window));  // binomial
}

}  // namespace
}  // namespace odosil::plant::test
