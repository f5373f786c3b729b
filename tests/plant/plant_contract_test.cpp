// The event-stream contract (order, timestamps), determinism, and input validation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "odosil/plant/io/input.hpp"
#include "plant_test_support.hpp"

namespace odosil::plant::test {
namespace {

TEST(EventStream, OrderPerCycleIsCanThenGitPerTachoThenTruthThenTick) {
  nlohmann::json in = nominal_input();
  in["driver"]["phases"] = {{{"mode", "traction"}, {"effort", 1.0}, {"until", {{"duration_s", 3.0}}}},
                            {{"mode", "brake"}, {"demand", 1.0}, {"until", {{"standstill", true}}}}};
  const PlantRun r = run(in, "order");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front().channel, "ODOSIL_HEADER");
  EXPECT_EQ(r.events.back().channel, "ODOSIL_TICK");
  long long cycle = 1, cycle_ns = 10000000;
  enum { kCan, kGit, kTruth } stage = kCan;
  int git_seen = 0;
  long long last_can_ns = 0;
  for (std::size_t i = 1; i < r.events.size(); ++i) {
    const auto& e = r.events[i];
    const long long lo = (cycle - 1) * cycle_ns, hi = cycle * cycle_ns;
    if (e.channel == "ODOSIL_CAN0") {
      ASSERT_EQ(stage, kCan);
      odosil_lcm::can_frame_t f{};
      f.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
      ASSERT_TRUE(f.t_ns > lo && f.t_ns <= hi);
      ASSERT_GE(f.t_ns, last_can_ns);
      last_can_ns = f.t_ns;
      ASSERT_EQ(e.timestamp_us, f.t_ns / 1000);
    } else if (e.channel == "ODOSIL_GIT") {
      ASSERT_NE(stage, kTruth);
      stage = kGit;
      odosil_lcm::git_edges_t g{};
      g.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
      ASSERT_EQ(g.tacho, git_seen);
      ASSERT_EQ(g.t_ns, hi);
      for (int k = 0; k < g.n; ++k) {
        ASSERT_TRUE(g.edge_t_ns[static_cast<std::size_t>(k)] > lo && g.edge_t_ns[static_cast<std::size_t>(k)] <= hi);
        if (k > 0) {
          ASSERT_GE(g.edge_t_ns[static_cast<std::size_t>(k)], g.edge_t_ns[static_cast<std::size_t>(k) - 1]);
        }
      }
      ++git_seen;
    } else if (e.channel == "ODOSIL_TRUTH") {
      ASSERT_EQ(git_seen, 2);
      stage = kTruth;
      odosil_lcm::truth_t t{};
      t.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
      ASSERT_EQ(t.cycle, cycle);
      ASSERT_EQ(t.t_ns, hi);
    } else if (e.channel == "ODOSIL_TICK") {
      ASSERT_EQ(stage, kTruth);
      odosil_lcm::tick_t t{};
      t.decode(e.data.data(), 0, static_cast<int>(e.data.size()));
      ASSERT_EQ(t.cycle, cycle);
      ASSERT_EQ(t.t_ns, hi);
      ASSERT_EQ(e.timestamp_us, hi / 1000);
      ++cycle;
      stage = kCan;
      git_seen = 0;
    } else {
      FAIL() << "unexpected channel " << e.channel;
    }
  }
}

TEST(Determinism, SameInputTwiceGivesByteIdenticalStreams) {
  nlohmann::json in = nominal_input();
  in["sensors"]["imu"]["accel_noise_density_mps2_per_rthz"] = 5.5e-4;
  in["sensors"]["imu"]["gyro_noise_density_rps_per_rthz"] = 7.7e-5;
  in["sensors"]["imu"]["accel_bias_random_walk_mps2_per_rts"] = 1e-4;
  in["sensors"]["imu"]["gyro_bias_turn_on_sigma_rps"] = 0.02;
  in["driver"]["phases"] = {{{"mode", "traction"}, {"effort", 1.0}, {"until", {{"speed_mps", 10.0}}}},
                            {{"mode", "brake"}, {"demand", 1.0}, {"until", {{"standstill", true}}}}};
  const PlantRun a = run(in, "determinism_a");
  const PlantRun b = run(in, "determinism_b");
  ASSERT_EQ(a.result.exit_code, 0);
  const std::string sa = read_file(a.path), sb = read_file(b.path);
  EXPECT_GT(sa.size(), 100000U);
  EXPECT_TRUE(sa == sb);
}

std::string input_error(const nlohmann::json& in) {
  try {
    parse_plant_input_text(in.dump(), "plant_input.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BadInput, MissingKeyNamesTheKeyPath) {
  nlohmann::json in = nominal_input();
  in["vehicle"]["davis"].erase("a_N");
  EXPECT_EQ(input_error(in), "plant_input.json: vehicle.davis.a_N: expected a number >= 0, got nothing (missing key)");
}

TEST(BadInput, WrongTypeNamesTheKeyPathAndTheValue) {
  nlohmann::json in = nominal_input();
  in["vehicle"]["davis"]["a_N"] = "x";
  EXPECT_EQ(input_error(in), "plant_input.json: vehicle.davis.a_N: expected a number >= 0, got \"x\"");
}

TEST(BadInput, NegativeTrackLengthIsRejected) {
  nlohmann::json in = nominal_input();
  in["track"]["length_m"] = -5.0;
  EXPECT_EQ(input_error(in), "plant_input.json: track.length_m: expected a number in (0, 1e+07], got -5.0");
}

TEST(BadInput, UnknownKeyAndArrayItemPathsAreNamed) {
  nlohmann::json in = nominal_input();
  in["vehicle"]["wheelsets"][2]["flange"] = 1;
  EXPECT_NE(input_error(in).find("vehicle.wheelsets[2].flange: unknown key"), std::string::npos);
  in = nominal_input();
  in["sensors"]["tachometers"][1]["wheelset"] = 9;
  EXPECT_NE(input_error(in).find("sensors.tachometers[1].wheelset: expected an integer in [0, 3]"), std::string::npos);
}

TEST(BadInput, TheBinaryExitsWith2AndNamesTheFileAndKey) {
  nlohmann::json in = nominal_input();
  in["vehicle"]["davis"]["a_N"] = "x";
  const std::string dir = scratch_dir();
  const std::string path = dir + "plant_input.json";
  std::ofstream(path) << in.dump();
  const std::string cmd = std::string(ODOSIL_PLANT_EXE) + " --input " + path + " --out " + dir +
                          "bad.lcm 2> " + dir + "bad.err";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_file(dir + "bad.err").find(path + ": vehicle.davis.a_N: expected a number >= 0, got \"x\""),
            std::string::npos);
}

TEST(Driver, MaxDurationReachedIsExit1) {
  nlohmann::json in = nominal_input();
  in["max_duration_s"] = 1.0;
  in["driver"]["phases"] = {{{"mode", "coast"}, {"until", {{"duration_s", 5.0}}}}};
  const PlantRun r = run(in, "max_duration");
  EXPECT_EQ(r.result.exit_code, 1);
}

// switches.end_at_max_duration: the same run is a finished one, every cycle up to
// max_duration_s emitted (100 cycles of 10 ms in 1 s) and the stream closed by a tick.
TEST(Driver, MaxDurationEndsTheRunWhenEndAtMaxDurationIsSet) {
  nlohmann::json in = nominal_input();
  in["max_duration_s"] = 1.0;
  in["switches"]["end_at_max_duration"] = true;
  in["driver"]["phases"] = {{{"mode", "coast"}, {"until", {{"duration_s", 5.0}}}}};
  const PlantRun r = run(in, "end_at_max_duration");
  EXPECT_EQ(r.result.exit_code, 0) << r.result.message;
  int ticks = 0;
  for (const auto& e : r.events) ticks += (e.channel == "ODOSIL_TICK") ? 1 : 0;
  EXPECT_EQ(ticks, 100);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().channel, "ODOSIL_TICK");
}

}  // namespace
}  // namespace odosil::plant::test
