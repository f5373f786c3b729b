#include "odosil/plant/io/can_bus.hpp"

#include <algorithm>
#include <utility>

namespace odosil::plant {

namespace {
constexpr std::uint64_t kCanFaultStream = 0x43414E4641554C54ULL;  // "CANFAULT": own random stream
}  // namespace

CanBus::CanBus(std::int64_t bitrate_bps, std::vector<CanFault> faults, std::uint64_t seed)
    : bitrate_bps_(bitrate_bps), faults_(std::move(faults)), prng_(seed ^ kCanFaultStream) {}

std::int64_t CanBus::bits_ns(int bits) const {
  // round(bits * 1e9 / bitrate) in integers.
  const std::int64_t num = static_cast<std::int64_t>(bits) * 1000000000LL;
  return (num + bitrate_bps_ / 2) / bitrate_bps_;
}

std::int64_t CanBus::put_on_bus(std::int64_t ready_ns, int dlc) {
  const std::int64_t start = std::max(ready_ns, bus_free_ns_);
  const std::int64_t end = start + bits_ns(frame_bits(dlc));
  bus_free_ns_ = end + bits_ns(kIntermissionBits);
  return end;
}

std::int64_t CanBus::transmit(std::int64_t ready_ns, int dlc) { return put_on_bus(ready_ns, dlc); }

bool CanBus::applies(const CanFault& f, std::uint32_t id, std::int64_t ready_ns) const {
  if (ready_ns < f.from_ns || ready_ns >= f.until_ns) return false;
  return f.ids.empty() || std::find(f.ids.begin(), f.ids.end(), id) != f.ids.end();
}

std::int64_t CanBus::next_babble_start(const CanFault** which) const {
  std::int64_t best = -1;
  for (const auto& f : faults_) {
    if (f.kind != CanFault::Kind::kBabble) continue;
    const std::int64_t s = std::max(bus_free_ns_, f.from_ns);
    if (s < f.until_ns && (best < 0 || s < best)) {
      best = s;
      *which = &f;
    }
  }
  return best;
}

void CanBus::babble_until(std::int64_t t_ns, std::uint32_t id, bool time_limit) {
  for (;;) {
    const CanFault* f = nullptr;
    const std::int64_t b = next_babble_start(&f);
    if (b < 0) return;
    // time_limit: every babble frame starting by t_ns. Otherwise t_ns is the ready time of a
    // frame with identifier id, which competes from max(ready, bus free) on: the babbler
    // wins if it starts first, or at the same arbitration point with a lower identifier.
    const std::int64_t start = std::max(t_ns, bus_free_ns_);
    const bool wins = time_limit ? b <= t_ns : (b < start || (b == start && f->babble_id < id));
    if (!wins) return;
    odosil_lcm::can_frame_t cf{};
    cf.t_ns = put_on_bus(b, f->babble_dlc);
    cf.bus = 0;
    cf.id = static_cast<std::int32_t>(f->babble_id);
    cf.extended = false;
    cf.dlc = static_cast<std::int8_t>(f->babble_dlc);
    for (int i = 0; i < f->babble_dlc; ++i) cf.data[i] = static_cast<std::int8_t>(0xFF);
    received_.push_back(cf);
    ++stats_.babble_frames;
  }
}

void CanBus::send(const odosil_lcm::can_frame_t& frame, std::int64_t ready_ns) {
  const std::uint32_t id = static_cast<std::uint32_t>(frame.id);
  ++stats_.sent;
  bool lost = false, duplicate = false;
  int corrupt_bit = -1;
  // One draw per applicable fault, in the order the faults are listed.
  for (const auto& f : faults_) {
    if (f.kind == CanFault::Kind::kBabble || !applies(f, id, ready_ns)) continue;
    const bool hit = prng_.uniform_open01() < f.probability;
    if (!hit) continue;
    switch (f.kind) {
      case CanFault::Kind::kLost: lost = true; break;
      case CanFault::Kind::kDuplicate: duplicate = true; break;
      case CanFault::Kind::kCorrupt: {
        const int nbits = 8 * std::max(1, static_cast<int>(frame.dlc));
        corrupt_bit = static_cast<int>(prng_.next_u64() % static_cast<std::uint64_t>(nbits));
        break;
      }
      case CanFault::Kind::kJitter: {
        const auto span = static_cast<std::uint64_t>(f.max_jitter_ns) + 1U;
        ready_ns += static_cast<std::int64_t>(prng_.next_u64() % span);
        ++stats_.jittered;
        break;
      }
      case CanFault::Kind::kBabble: break;
    }
  }
  // The sender's transmit buffer: frames that ended by ready_ns have left it.
  std::deque<std::int64_t>& buffer = tx_buffer_end_ns_[id];
  while (!buffer.empty() && buffer.front() <= ready_ns) buffer.pop_front();
  if (buffer.size() >= kTxBufferFrames) {
    ++stats_.tx_buffer_full;
    return;
  }
  // Arbitration against the babbler, then the frame itself.
  babble_until(ready_ns, id, false);
  odosil_lcm::can_frame_t rx = frame;
  rx.t_ns = put_on_bus(ready_ns, frame.dlc);
  buffer.push_back(rx.t_ns);
  if (corrupt_bit >= 0) {
    rx.data[corrupt_bit / 8] = static_cast<std::int8_t>(
        static_cast<std::uint8_t>(rx.data[corrupt_bit / 8]) ^ static_cast<std::uint8_t>(1U << (corrupt_bit % 8)));
    ++stats_.corrupted;
  }
  if (lost) ++stats_.lost;
  else received_.push_back(rx);
  if (duplicate) {
    babble_until(bus_free_ns_, id, false);
    odosil_lcm::can_frame_t again = rx;
    again.t_ns = put_on_bus(bus_free_ns_, frame.dlc);
    buffer.back() = again.t_ns;  // the mailbox is busy until the repeat has gone
    received_.push_back(again);
    ++stats_.duplicated;
  }
}

}  // namespace odosil::plant
