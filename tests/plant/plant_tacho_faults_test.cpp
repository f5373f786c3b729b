// Tachometer errors and faults (tachometer.hpp): each has the effect its definition says,
// checked against closed-form counts (binomial and Poisson bounds) and edge times.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_support.hpp"

namespace odosil::plant::test {
namespace {

constexpr double kR = 0.46;  // wheel radius of the fixture
constexpr int kN = 200;
constexpr double kV = 20.0;
constexpr double kT = 2.0;

int count(const std::vector<Edge>& e, int code) {
  int n = 0;
  for (const Edge& x : e) n += x.code == code;
  return n;
}
nlohmann::json constant_speed(const nlohmann::json& faults) {
  nlohmann::json in = frictionless_input();
  in["driver"]["initial_speed_mps"] = kV;
  in["driver"]["phases"] = {{{"mode", "coast"}, {"until", {{"duration_s", kT}}}}};
  in["sensors"]["faults"] = faults;
  return in;
}
// Pulses per channel at constant speed: N per revolution.
double pulses() { return kN * kV * kT / (2.0 * M_PI * kR); }

TEST(TachoFaults, MissingPulsesLoseTheConfiguredFractionWithinBinomialBounds) {
  const double p = 0.1;
  const PlantRun r = run(constant_speed({{{"sensor", "tacho0"}, {"kind", "missing_pulses"}, {"from_s", 0.0},
                                          {"until_s", 10.0}, {"probability", p}}}), "tf_missing");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<Edge> e0 = edges_of(r, 0), e1 = edges_of(r, 1);
  const double n = pulses();
  for (int ch = 0; ch < 2; ++ch) {
    const int rises_ref = count(e1, ch | 2), rises = count(e0, ch | 2);
    EXPECT_NEAR(rises_ref, n, 1.0);  // the fault-free axle: N pulses per revolution
    const double lost = (rises_ref - rises) / static_cast<double>(rises_ref);
    EXPECT_NEAR(lost, p, 4.0 * std::sqrt(p * (1 - p) / n)) << "channel " << ch;
    EXPECT_EQ(count(e0, ch), rises);  // a lost pulse loses its rising and its falling edge
  }
}

TEST(TachoFaults, ExtraPulsesAddTheConfiguredFractionWithinBinomialBounds) {
  const double p = 0.05;
  const PlantRun r = run(constant_speed({{{"sensor", "tacho1"}, {"kind", "extra_pulses"}, {"from_s", 0.0},
                                          {"until_s", 10.0}, {"probability", p}, {"pulse_width_s", 5e-6}}}),
                         "tf_extra");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double extra = (static_cast<double>(edges_of(r, 1).size()) - static_cast<double>(edges_of(r, 0).size())) / 2.0;
  const double n = 2.0 * pulses();  // both channels
  EXPECT_NEAR(extra / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
}

TEST(TachoFaults, DeadChannelGivesNoEdgesOnItAndLeavesTheOtherAlone) {
  const PlantRun r = run(constant_speed({{{"sensor", "tacho0"}, {"kind", "dead_channel"}, {"from_s", 0.0},
                                          {"until_s", 10.0}, {"channel", 1}}}), "tf_deadch");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<Edge> e0 = edges_of(r, 0), e1 = edges_of(r, 1);
  EXPECT_EQ(count(e0, 1) + count(e0, 3), 0);
  EXPECT_EQ(count(e0, 0) + count(e0, 2), count(e1, 0) + count(e1, 2));
}

TEST(TachoFaults, StuckSensorGivesNoEdgesAtAllInItsWindowAndRecoversAfter) {
  const PlantRun r = run(constant_speed({{{"sensor", "tacho0"}, {"kind", "stuck"}, {"from_s", 0.5},
                                          {"until_s", 1.5}}}), "tf_stuck");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int in_window = 0, after = 0;
  for (const Edge& x : edges_of(r, 0)) {
    in_window += x.t_ns >= 500000000LL && x.t_ns < 1500000000LL;
    after += x.t_ns >= 1500000000LL;
  }
  EXPECT_EQ(in_window, 0);
  EXPECT_NEAR(after, 4.0 * pulses() * 0.5 / kT, 3.0);  // counts again after the window
}

TEST(TachoFaults, DeadSensorByPositionDropsBothLinesThenIsSilent) {
  // Window 10..30 m = 0.5..1.5 s at 20 m/s: at most one falling edge per line at its start.
  const PlantRun r = run(constant_speed({{{"sensor", "tacho1"}, {"kind", "dead"}, {"from_m", 10.0},
                                          {"until_m", 30.0}}}), "tf_dead");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  std::vector<Edge> w;
  for (const Edge& x : edges_of(r, 1))
    if (x.t_ns >= 500000000LL && x.t_ns < 1500000000LL) w.push_back(x);
  ASSERT_LE(w.size(), 2U);
  for (const Edge& x : w) {
    EXPECT_EQ(x.code & 2, 0) << "only falling edges";
    EXPECT_LT(x.t_ns, 500000000LL + 200000LL) << "at the first true edge of the window";
  }
}

TEST(TachoFaults, ToothSpacingErrorStaysWithinItsStatedBound) {
  // sigma 0.2 Delta bounded at 0.1 Delta: every edge within 0.1 Delta / omega of its nominal
  // instant, and the bound reached (about 62 % of 800 flanks lie beyond 0.5 sigma)
  const double delta = M_PI / (2.0 * kN), sigma = 0.2 * delta, max = 0.1 * delta, omega = kV / kR;
  nlohmann::json in = constant_speed(nlohmann::json::array());
  in["sensors"]["tachometers"][0]["tooth_error_sigma_rad"] = sigma;
  in["sensors"]["tachometers"][0]["tooth_error_max_rad"] = max;
  const PlantRun r = run(in, "tf_jitter_bounded");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<Edge> e = edges_of(r, 0);
  ASSERT_GT(e.size(), 800U);
  double worst = 0.0;
  for (std::size_t j = 1; j <= e.size(); ++j) {
    const double nominal_ns = (static_cast<double>(j) * delta - 0.5 * delta) / omega * 1e9;
    worst = std::max(worst, std::fabs((static_cast<double>(e[j - 1].t_ns) - nominal_ns) * 1e-9));
  }
  EXPECT_LE(worst, max / omega + 2e-9);  // + the nanosecond stamps
  EXPECT_GE(worst, 0.99 * max / omega);
}

TEST(TachoFaults, ToothSpacingErrorGivesEdgeTimeDeviationsOfSigmaOverOmega) {
  const double delta = M_PI / (2.0 * kN), sigma = 0.2 * delta, omega = kV / kR;
  nlohmann::json in = constant_speed(nlohmann::json::array());
  in["sensors"]["tachometers"][0]["tooth_error_sigma_rad"] = sigma;
  const PlantRun r = run(in, "tf_jitter");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const std::vector<Edge> e = edges_of(r, 0);
  // Edge j at theta = j*Delta + e_j, theta = omega*t + Delta/2: deviation e_j / omega.
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t j = 1; j <= e.size(); ++j) {
    const double nominal_ns = (static_cast<double>(j) * delta - 0.5 * delta) / omega * 1e9;
    const double d = (static_cast<double>(e[j - 1].t_ns) - nominal_ns) * 1e-9;
    sum += d;
    sum2 += d * d;
  }
  const double n = static_cast<double>(e.size());
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // 4N = 800 distinct tooth flanks: the sample sd is within about 4/sqrt(2*800) = 10 %.
  EXPECT_NEAR(sd, sigma / omega, 0.1 * sigma / omega);
  EXPECT_LT(std::fabs(mean), 4.0 * sigma / omega / std::sqrt(800.0));
}

TEST(TachoFaults, NoiseBurstAddsPoissonCountOfSpuriousPulses) {
  const double rate = 2000.0, dur = 1.0;
  const PlantRun r = run(constant_speed({{{"sensor", "tacho0"}, {"kind", "noise_burst"}, {"from_s", 0.5},
                                          {"until_s", 0.5 + dur}, {"rate_hz", rate}, {"pulse_width_s", 2e-6}}}),
                         "tf_noise");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double spurious = (static_cast<double>(edges_of(r, 0).size()) - static_cast<double>(edges_of(r, 1).size())) / 2.0;
  EXPECT_NEAR(spurious, rate * dur, 4.0 * std::sqrt(rate * dur) + 1.0);
}

TEST(TachoFaults, SameSeedGivesTheSameFaultyEdges) {
  const nlohmann::json f = {{{"sensor", "tacho0"}, {"kind", "missing_pulses"}, {"from_s", 0.0},
                             {"until_s", 10.0}, {"probability", 0.3}}};
  const PlantRun a = run(constant_speed(f), "tf_det_a"), b = run(constant_speed(f), "tf_det_b");
  EXPECT_EQ(read_file(a.path), read_file(b.path));
}

}  // namespace
}  // namespace odosil::plant::test
