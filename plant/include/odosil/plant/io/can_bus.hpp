// Classic CAN bus timing and bus faults.
//
// Timing. A frame's transmission time is counted in bits of a classic data frame with an
// 11-bit identifier, NOMINAL (no stuff bits):
//   SOF 1 + ID 11 + RTR 1 + IDE 1 + r0 1 + DLC 4 + data 8*dlc + CRC 15 + CRC delimiter 1
//   + ACK slot 1 + ACK delimiter 1 + EOF 7  = 44 + 8*dlc bits  (108 bits = 216 us for 8 bytes
//   at 500 kbit/s), followed by a 3-bit intermission before the next frame may start.
// Frames on one bus never overlap: a frame ready while the bus is busy waits for it.
// Frames are queued in the order they are offered (the IMU offers ACCEL before GYRO, which
// is also the arbitration order of their identifiers).
//
// Faults (plant input sensors.can.faults, docs/interfaces.md "CAN bus faults"), each active
// for frames whose ready time is in [from_ns, until_ns), for the identifiers listed (all when
// the list is empty), and applied with `probability` by one uniform draw per frame and fault
// from the bus's own generator (seeded from the scenario seed), so a run is reproducible:
//   lost      the frame is transmitted (it uses its bus time) but not received;
//   corrupt   one payload bit, drawn uniformly among the 8*dlc bits, is inverted on the way
//             to the receiver (the E2E CRC-8 then fails: it detects every single-bit error);
//   duplicate the frame is transmitted a second time right after the first (same payload,
//             so the same alive counter);
//   jitter    the frame becomes ready a uniform draw in [0, max_jitter_ns] later;
//   babble    a node transmits `babble_dlc`-byte frames with identifier `babble_id` back to
//             back during the window. At each arbitration point the lowest identifier wins:
//             frames with a higher identifier than the babbler wait to the end of the window,
//             those with a lower one get through between two babble frames. The babble
//             frames are received too (they are traffic on the bus).
//
// Transmit buffers. Each identifier's sender holds at most kTxBufferFrames frames waiting
// for the bus (a CAN controller's transmit mailboxes: three in ST's bxCAN, for example).
// A frame is in its buffer from its ready
// time to its end of frame. A frame offered while the buffer is full is not sent (counted in
// tx_buffer_full): its sender has already counted it, so the receiver sees the alive counter
// skip. Without this bound a babble would queue every frame of its window and deliver
// seconds-old frames back to back after it, which no controller does.
#pragma once

#include <cstdint>
#include <cstddef>
#include <deque>
#include <map>
#include <vector>

#include <odosil_lcm/can_frame_t.hpp>

#include "odosil/plant/core/prng.hpp"
#include "odosil/plant/io/can_fault.hpp"

namespace odosil::plant {

/// What the faults did over a run (for tests and logs).
struct CanBusStats {
  std::uint64_t sent = 0;         ///< data frames offered
  std::uint64_t lost = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t jittered = 0;
  std::uint64_t babble_frames = 0;
  std::uint64_t tx_buffer_full = 0;  ///< frames not sent: their identifier's buffer was full
};

class CanBus {
 public:
  static constexpr int kIntermissionBits = 3;
  static constexpr std::size_t kTxBufferFrames = 3;  ///< frames one identifier may have waiting
  explicit CanBus(std::int64_t bitrate_bps, std::vector<CanFault> faults = {},
                  std::uint64_t seed = 0);

  static int frame_bits(int dlc) { return 44 + 8 * dlc; }
  /// Duration of `bits` bit times [ns], rounded to the nearest ns.
  std::int64_t bits_ns(int bits) const;
  /// Transmits a frame that is ready at `ready_ns`; returns its end-of-frame time [ns].
  /// Timing only (no faults, no babbler, nothing queued).
  std::int64_t transmit(std::int64_t ready_ns, int dlc);

  /// Offers `frame` (its t_ns ignored) to the bus at `ready_ns`, in non-decreasing ready
  /// order: schedules it with the faults and queues what the receiver gets, t_ns = the
  /// end-of-frame time.
  void send(const odosil_lcm::can_frame_t& frame, std::int64_t ready_ns);
  /// Calls fn(frame) for every received frame with t_ns <= t_ns_limit, in time order
  /// (babble frames that start by t_ns_limit are put on the bus first).
  template <typename F>
  void deliver_until(std::int64_t t_ns_limit, F&& fn) {
    babble_until(t_ns_limit, 0x7FFFFFFF, true);
    while (!received_.empty() && received_.front().t_ns <= t_ns_limit) {
      fn(received_.front());
      received_.pop_front();
    }
  }
  const CanBusStats& stats() const { return stats_; }

 private:
  bool applies(const CanFault& f, std::uint32_t id, std::int64_t ready_ns) const;
  /// Puts babble frames on the bus: those starting by t_ns (time_limit), or those that win
  /// the bus before a frame with identifier `id` ready at t_ns.
  void babble_until(std::int64_t t_ns, std::uint32_t id, bool time_limit);
  /// Start of the next babble frame if the babbler is active when the bus is free, else -1.
  std::int64_t next_babble_start(const CanFault** which) const;
  std::int64_t put_on_bus(std::int64_t ready_ns, int dlc);  ///< returns the end-of-frame time

  std::int64_t bitrate_bps_;
  std::int64_t bus_free_ns_ = 0;  ///< earliest start of the next frame
  std::vector<CanFault> faults_;
  Prng prng_;
  std::deque<odosil_lcm::can_frame_t> received_;
  /// per identifier: end-of-frame times of its frames still in the transmit buffer
  std::map<std::uint32_t, std::deque<std::int64_t>> tx_buffer_end_ns_;
  CanBusStats stats_;
};

}  // namespace odosil::plant
