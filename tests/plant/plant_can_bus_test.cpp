// CAN bus model: timing against the bit count of a classic frame, and the injectable bus
// faults (lost, corrupt, duplicate, jitter, babble) against their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "odosil/plant/io/can_bus.hpp"

namespace odosil::plant {
namespace {

// Independent bitwise CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF), as written in
// SAE J1850 / AUTOSAR E2E profile 1, not the plant's implementation.
std::uint8_t ref_crc8(const std::vector<std::uint8_t>& bytes) {
  std::uint8_t crc = 0xFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0x1D) : static_cast<std::uint8_t>(crc << 1);
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

std::uint8_t ref_frame_crc(std::uint32_t id, const odosil_lcm::can_frame_t& f) {
  std::vector<std::uint8_t> b = {static_cast<std::uint8_t>(id & 0xFF), static_cast<std::uint8_t>((id >> 8) & 0xFF)};
  for (int i = 1; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(f.data[i]));
  return ref_crc8(b);
}

odosil_lcm::can_frame_t frame(std::uint32_t id, std::uint8_t counter) {
  odosil_lcm::can_frame_t f{};
  f.id = static_cast<std::int32_t>(id);
  f.dlc = 8;
  f.data[1] = static_cast<std::int8_t>(counter & 0x0F);
  for (int i = 2; i < 8; ++i) f.data[i] = static_cast<std::int8_t>(0x11 * i);
  f.data[0] = static_cast<std::int8_t>(ref_frame_crc(id, f));
  return f;
}

std::vector<odosil_lcm::can_frame_t> drain(CanBus& bus, std::int64_t until_ns) {
  std::vector<odosil_lcm::can_frame_t> out;
  bus.deliver_until(until_ns, [&](const odosil_lcm::can_frame_t& f) { out.push_back(f); });
  return out;
}

constexpr std::int64_t kMs = 1000000;

TEST(CanBus, ReferenceCrcHasTheCheckValueOfTheStandard) {
  EXPECT_EQ(ref_crc8({'1', '2', '3', '4', '5', '6', '7', '8', '9'}), 0x4B);
}

TEST(CanBus, EightByteFrameTakes108BitTimes_216usAt500kbps) {
  CanBus bus(500000);
  bus.send(frame(0x100, 0), 1 * kMs);
  const auto rx = drain(bus, 10 * kMs);
  ASSERT_EQ(rx.size(), 1u);
  EXPECT_EQ(rx[0].t_ns, 1 * kMs + 216000);
}

TEST(CanBus, BackToBackFramesAreSeparatedByFrameTimePlusThreeBitIntermission) {
  CanBus bus(500000);
  bus.send(frame(0x100, 0), 0);
  bus.send(frame(0x101, 0), 0);
  const auto rx = drain(bus, 10 * kMs);
  ASSERT_EQ(rx.size(), 2u);
  EXPECT_EQ(rx[1].t_ns - rx[0].t_ns, 216000 + 6000);  // (108 + 3) bits at 2 us
}

TEST(CanBusFaults, LostFramesAreNotReceivedInsideTheWindowOnly) {
  CanFault f;
  f.kind = CanFault::Kind::kLost;
  f.from_ns = 10 * kMs;
  f.until_ns = 20 * kMs;
  CanBus bus(500000, {f}, 1);
  int received_in = 0, received_out = 0;
  for (int k = 0; k < 30; ++k) {
    bus.send(frame(0x100, static_cast<std::uint8_t>(k)), k * kMs);
    const auto n = static_cast<int>(drain(bus, k * kMs + kMs - 1).size());
    ((k >= 10 && k < 20) ? received_in : received_out) += n;
  }
  EXPECT_EQ(received_in, 0);
  EXPECT_EQ(received_out, 20);
  EXPECT_EQ(bus.stats().lost, 10u);
}

TEST(CanBusFaults, LossProbabilityFollowsTheBinomialLaw) {
  CanFault f;
  f.kind = CanFault::Kind::kLost;
  f.until_ns = 1000000 * kMs;
  f.probability = 0.2;
  CanBus bus(500000, {f}, 7);
  const int n = 20000;
  for (int k = 0; k < n; ++k) bus.send(frame(0x100, 0), static_cast<std::int64_t>(k) * kMs);
  // mean n p = 4000, sigma = sqrt(n p (1-p)) = 56.6: within 5 sigma
  EXPECT_NEAR(static_cast<double>(bus.stats().lost), 4000.0, 5.0 * std::sqrt(n * 0.2 * 0.8));
}

TEST(CanBusFaults, CorruptedFrameDiffersInExactlyOneBitAndFailsTheE2eCrc) {
  CanFault f;
  f.kind = CanFault::Kind::kCorrupt;
  f.until_ns = 1000 * kMs;
  CanBus bus(500000, {f}, 3);
  for (int k = 0; k < 200; ++k) {
    const auto sent = frame(0x100, static_cast<std::uint8_t>(k));
    bus.send(sent, k * kMs);
    const auto rx = drain(bus, k * kMs + kMs - 1);
    ASSERT_EQ(rx.size(), 1u);
    int diff_bits = 0;
    for (int i = 0; i < 8; ++i)
      diff_bits += __builtin_popcount(static_cast<unsigned>(static_cast<std::uint8_t>(rx[0].data[i] ^ sent.data[i])));
    EXPECT_EQ(diff_bits, 1);
    EXPECT_NE(static_cast<std::uint8_t>(rx[0].data[0]), ref_frame_crc(0x100, rx[0]));
  }
}

TEST(CanBusFaults, OnlyTheListedIdentifiersAreAffected) {
  CanFault f;
  f.kind = CanFault::Kind::kCorrupt;
  f.until_ns = 1000 * kMs;
  f.ids = {0x101};
  CanBus bus(500000, {f}, 3);
  bus.send(frame(0x100, 1), 0);
  bus.send(frame(0x101, 1), 0);
  const auto rx = drain(bus, kMs);
  ASSERT_EQ(rx.size(), 2u);
  EXPECT_EQ(static_cast<std::uint8_t>(rx[0].data[0]), ref_frame_crc(0x100, rx[0]));
  EXPECT_NE(static_cast<std::uint8_t>(rx[1].data[0]), ref_frame_crc(0x101, rx[1]));
}

TEST(CanBusFaults, DuplicatedFrameRepeatsThePayloadOneFrameSlotLater) {
  CanFault f;
  f.kind = CanFault::Kind::kDuplicate;
  f.until_ns = 1000 * kMs;
  CanBus bus(500000, {f}, 3);
  bus.send(frame(0x100, 5), 0);
  const auto rx = drain(bus, kMs);
  ASSERT_EQ(rx.size(), 2u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(rx[0].data[i], rx[1].data[i]);
  EXPECT_EQ(rx[1].t_ns - rx[0].t_ns, 222000);
}

TEST(CanBusFaults, JitterDelaysWithinItsBoundAndNeverEarly) {
  CanFault f;
  f.kind = CanFault::Kind::kJitter;
  f.until_ns = 100000 * kMs;
  f.max_jitter_ns = 300000;
  CanBus bus(500000, {f}, 11);
  std::int64_t lo = 1 << 30, hi = -1;
  for (int k = 0; k < 2000; ++k) {
    bus.send(frame(0x100, 0), k * kMs);
    for (const auto& r : drain(bus, k * kMs + kMs - 1)) {
      const std::int64_t extra = r.t_ns - (k * kMs + 216000);
      lo = std::min(lo, extra);
      hi = std::max(hi, extra);
    }
  }
  EXPECT_GE(lo, 0);
  EXPECT_LE(hi, 300000);
  EXPECT_GT(hi, 270000);  // uniform over 2000 draws reaches the top 10 % of the range
  EXPECT_LT(lo, 30000);
}

TEST(CanBusFaults, BabblingHighPriorityNodeDelaysLowerPriorityFramesToTheEndOfTheWindow) {
  CanFault f;
  f.kind = CanFault::Kind::kBabble;
  f.from_ns = 10 * kMs;
  f.until_ns = 20 * kMs;
  f.babble_id = 0x000;
  CanBus bus(500000, {f}, 1);
  bus.send(frame(0x100, 0), 12 * kMs);
  const auto rx = drain(bus, 30 * kMs);
  // babble frames every 222 us from 10 ms: the last starts before 20 ms at 10 ms + 45*222 us
  // = 19.99 ms and ends at 20.206 ms; the waiting frame starts 3 bits later, ends 216 us on.
  std::int64_t data_end = -1;
  int babble = 0;
  for (const auto& r : rx) {
    if (r.id == 0x100) data_end = r.t_ns;
    else ++babble;
  }
  EXPECT_EQ(babble, 46);
  EXPECT_EQ(data_end, 10 * kMs + 45 * 222000 + 216000 + 6000 + 216000);
  for (std::size_t i = 1; i < rx.size(); ++i) EXPECT_GE(rx[i].t_ns - rx[i - 1].t_ns, 222000);  // no overlap
}

// A sender's transmit buffer holds three frames (the mailboxes of a bxCAN controller): a
// 40 ms radar-like stream under a 1 s babble keeps the three frames offered first, drops the
// 22 offered while they wait, and sends the first frame offered after the window at once.
TEST(CanBusFaults, ABabbleLeavesAtMostThreeFramesOfAnIdentifierWaiting) {
  CanFault f;
  f.kind = CanFault::Kind::kBabble;
  f.from_ns = 10 * kMs;
  f.until_ns = 1010 * kMs;
  f.babble_id = 0x000;
  CanBus bus(500000, {f}, 1);
  for (int k = 0; k < 40; ++k) bus.send(frame(0x110, static_cast<std::uint8_t>(k)), (20 + 40 * k) * kMs);
  std::vector<int> counters;
  std::vector<std::int64_t> ends;
  for (const auto& r : drain(bus, 2000 * kMs)) {
    if (r.id != 0x110) continue;
    counters.push_back(r.data[1] & 0x0F);
    ends.push_back(r.t_ns);
  }
  // offered at 20 + 40 k ms: k = 0..24 inside the window (k = 24 at 980 ms), 25..39 after it
  // (k = 25 at 1020 ms, when the three waiting frames have gone out just after 1010 ms).
  ASSERT_EQ(counters.size(), 3U + 15U);
  EXPECT_EQ(counters[0], 0);
  EXPECT_EQ(counters[1], 1);
  EXPECT_EQ(counters[2], 2);
  EXPECT_EQ(counters[3], 25 & 0x0F);  // the alive counter skips the 22 frames not sent
  EXPECT_GT(ends[0], 1010 * kMs);     // the three waited to the end of the window
  EXPECT_LT(ends[2], 1012 * kMs);
  EXPECT_EQ(bus.stats().tx_buffer_full, 22U);
}

TEST(CanBusFaults, HigherPriorityFrameWinsArbitrationAgainstTheBabbler) {
  CanFault f;
  f.kind = CanFault::Kind::kBabble;
  f.from_ns = 10 * kMs;
  f.until_ns = 20 * kMs;
  f.babble_id = 0x200;
  CanBus bus(500000, {f}, 1);
  bus.send(frame(0x100, 0), 12 * kMs);
  std::int64_t data_end = -1;
  for (const auto& r : drain(bus, 30 * kMs))
    if (r.id == 0x100) data_end = r.t_ns;
  // ready at 12 ms, inside babble frame 9 ([11.998, 12.214) ms + 3 bits): wins the next
  // arbitration at 10 ms + 10*222 us = 12.22 ms, ends 216 us later.
  EXPECT_EQ(data_end, 10 * kMs + 10 * 222000 + 216000);
}

TEST(CanBusFaults, SameSeedSameFaultsDifferentSeedDifferentFaults) {
  auto run = [](std::uint64_t seed) {
    CanFault f;
    f.kind = CanFault::Kind::kLost;
    f.until_ns = 100000 * kMs;
    f.probability = 0.5;
    CanBus bus(500000, {f}, seed);
    std::vector<std::int64_t> t;
    for (int k = 0; k < 500; ++k) {
      bus.send(frame(0x100, 0), k * kMs);
      for (const auto& r : drain(bus, k * kMs + kMs - 1)) t.push_back(r.t_ns);
    }
    return t;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

}  // namespace
}  // namespace odosil::plant
