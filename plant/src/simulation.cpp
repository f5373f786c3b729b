#include "odosil/plant/core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <odosil_lcm/balise_t.hpp>
#include <odosil_lcm/can_frame_t.hpp>
#include <odosil_lcm/git_edges_t.hpp>
#include <odosil_lcm/header_t.hpp>
#include <odosil_lcm/tick_t.hpp>
#include <odosil_lcm/truth_t.hpp>

#include "odosil/plant/core/driver.hpp"
#include "odosil/plant/core/integrator.hpp"
#include "odosil/plant/io/can_bus.hpp"
#include "odosil/plant/sensors/balise.hpp"
#include "odosil/plant/sensors/gnss.hpp"
#include "odosil/plant/sensors/imu.hpp"
#include "odosil/plant/sensors/radar.hpp"
#include "odosil/plant/sensors/tachometer.hpp"
#include "odosil/plant/track/track.hpp"
#include "odosil/plant/track/track_geometry.hpp"
#include "odosil/plant/vehicle/longitudinal_model.hpp"
#include "odosil/plant/vehicle/vehicle3d_model.hpp"
#include "odosil/plant/vehicle/wsp.hpp"

namespace odosil::plant {
namespace {

constexpr int kRootUntil = 0;
constexpr int kRootLatch = 1;

class PlantSystem final : public OdeSystem {
 public:
  PlantSystem(VehicleModel& m, Driver& d) : model_(m), driver_(d) {}
  DriverCommand command(const double* y) const {
    return driver_.command(model_.position_m(y), model_.speed_mps(y), model_);
  }
  void rhs(double t, const double* y, double* ydot) override {
    model_.derivatives(t, y, command(y), ydot);
  }
  int num_roots() const override { return 2; }
  void roots(double t, const double* y, double* g) override {
    const double s = model_.position_m(y), v = model_.speed_mps(y);
    g[kRootUntil] = (driver_.finished() || finishing_) ? 1.0 : driver_.until_root(t, s, v, model_);
    g[kRootLatch] = model_.latched() ? model_.hold_margin_N(y, command(y))
                                     : std::fabs(v) - model_.standstill_speed_mps();
  }
  std::vector<int> directions() const {
    return {(driver_.finished() || finishing_) ? 0 : driver_.until_direction(), -1};
  }
  bool finishing_ = false;

 private:
  VehicleModel& model_;
  Driver& driver_;
};

/// The WSP and anti-slip sampled on their own grids (sample k at k*T); their outputs are
/// written into the model's discrete inputs. apply() returns true when an input changed.
class Controllers {
 public:
  Controllers(const PlantInput& in, VehicleModel& model)
      : model_(model),
        wsp_(in.vehicle.brake.wsp, in.vehicle.wheelsets),
        as_(in.vehicle.traction.anti_slip, in.vehicle.wheelsets),
        wsp_on_(in.wsp_enabled && std::any_of(in.vehicle.wheelsets.begin(), in.vehicle.wheelsets.end(),
                                              [](const WheelsetParams& w) { return w.braked; })),
        as_on_(in.anti_slip_enabled && std::any_of(in.vehicle.wheelsets.begin(), in.vehicle.wheelsets.end(),
                                                   [](const WheelsetParams& w) { return w.powered; })) {}

  /// Time of the next sample of either controller (+inf when both are off).
  double next_sample_s() const {
    double t = std::numeric_limits<double>::infinity();
    if (wsp_on_) t = std::min(t, static_cast<double>(wsp_k_) * wsp_.period_s());
    if (as_on_) t = std::min(t, static_cast<double>(as_k_) * as_.period_s());
    return t;
  }
  /// Runs the controllers due at t (t == next_sample_s()) on state y; true if an input changed.
  bool sample(double t_s, const double* y, const DriverCommand& cmd) {
    // Peripheral speeds in the direction of travel selected (cmd.direction, the handle): the
    // controllers' reference speeds, slip thresholds and criteria assume forward motion, and
    // a reversed train is its own mirror image (exactly the raw speeds when forward).
    std::vector<double> v(static_cast<std::size_t>(model_.num_wheelsets()));
    for (int i = 0; i < model_.num_wheelsets(); ++i) {
      const double w = model_.wheel_speed_mps(y, i);
      v[static_cast<std::size_t>(i)] = cmd.direction < 0.0 ? -w : w;
    }
    bool changed = false;
    if (wsp_on_ && static_cast<double>(wsp_k_) * wsp_.period_s() <= t_s) {
      wsp_.sample(t_s, v, (cmd.brake_demand > 0.0 || cmd.emergency) && !model_.latched());
      for (int i = 0; i < model_.num_wheelsets(); ++i) {
        if (model_.valve_command(i) != wsp_.command(i)) { model_.set_valve_command(i, wsp_.command(i)); changed = true; }
      }
      ++wsp_k_;
    }
    if (as_on_ && static_cast<double>(as_k_) * as_.period_s() <= t_s) {
      as_.sample(t_s, v, cmd.traction_effort > 0.0 && !model_.latched());
      for (int i = 0; i < model_.num_wheelsets(); ++i) {
        if (model_.torque_factor(i) != as_.torque_factor(i)) { model_.set_torque_factor(i, as_.torque_factor(i)); changed = true; }
      }
      ++as_k_;
    }
    return changed;
  }
  std::int8_t wsp_state(int i) const { return wsp_on_ ? static_cast<std::int8_t>(wsp_.state(i)) : 0; }
  /// The model's discrete inputs that sample() writes (valve commands, torque factors).
  struct Inputs {
    std::vector<ValveCommand> valve;
    std::vector<double> factor;
  };
  Inputs inputs() const {
    Inputs u;
    for (int i = 0; i < model_.num_wheelsets(); ++i) {
      u.valve.push_back(model_.valve_command(i));
      u.factor.push_back(model_.torque_factor(i));
    }
    return u;
  }
  void apply(const Inputs& u) {
    for (int i = 0; i < model_.num_wheelsets(); ++i) {
      model_.set_valve_command(i, u.valve[static_cast<std::size_t>(i)]);
      model_.set_torque_factor(i, u.factor[static_cast<std::size_t>(i)]);
    }
  }

 private:
  VehicleModel& model_;
  WheelSlideProtection wsp_;
  AntiSlip as_;
  bool wsp_on_, as_on_;
  std::int64_t wsp_k_ = 0, as_k_ = 0;
};

/// The truth of one cycle as its LCM message: the adapter from ModelOutputs to the generated
/// type, at the edge (the controllers' per-axle fields are the caller's).
odosil_lcm::truth_t truth_to_lcm(std::int64_t tick_ns, std::int64_t cycle, double s0_m, const ModelOutputs& mo,
                                 int n_wheelsets, double brake_demand) {
  odosil_lcm::truth_t tr{};
  tr.t_ns = tick_ns;
  tr.cycle = cycle;
  tr.s_m = mo.s_m - s0_m;  // displacement since the start (mo.s_m: track position)
  tr.path_m = mo.path_m;
  tr.v_mps = mo.v_mps;
  tr.a_mps2 = mo.a_mps2;
  tr.n_wheelsets = static_cast<std::int8_t>(n_wheelsets);
  tr.wheel_speed_mps = mo.wheel_speed_mps;
  tr.creepage = mo.creepage;
  for (int a = 0; a < 3; ++a) {
    tr.specific_force_mps2[a] = mo.specific_force_mps2[a];
    tr.rate_rps[a] = mo.rate_rps[a];
    tr.attitude_rad[a] = mo.attitude_rad[a];
  }
  tr.wheelset_lateral_m = mo.lateral_m;
  tr.mu = mo.mu;
  tr.brake_torque_nm = mo.brake_torque_Nm;
  tr.traction_torque_nm = mo.traction_torque_Nm;
  tr.brake_demand = brake_demand;
  tr.distributor_pressure_pa = mo.distributor_pressure_Pa;
  tr.brake_cylinder_pressure_pa = mo.cylinder_pressure_Pa;
  return tr;
}

/// One plant run. The event source is the solver: each step() gives an interval (t, tb] of
/// dense output (for the full 3D model cut at the first controller sample that changes an
/// input); the handlers below find the sensor events in it (tachometer edges, IMU, radar,
/// GNSS and BTM samples, CAN frames, cycles) and publish them; the segment-end handlers then
/// decide what the discrete parts do at tb (controller sample, root of a phase condition or
/// the standstill latch, end of the run).
class PlantRun {
 public:
  PlantRun(const PlantInput& in, EventStream& out);
  RunResult execute(bool progress);

 private:
  struct Outgoing { std::int64_t ready_ns; std::uint64_t seq; odosil_lcm::can_frame_t frame; };

  static std::unique_ptr<VehicleModel> make_model(const PlantInput& in, const Track& track);
  void publish_header();
  void set_up_sensors();
  double tick_time_s(std::int64_t k) const { return static_cast<double>(k * cycle_ns_) * 1e-9; }
  double end_time_s() const { return final_tick_ < 0 ? in_.max_duration_s : tick_time_s(final_tick_); }
  void set_stop();
  const ModelOutputs& outputs_at(std::int64_t ts_ns);
  // Discrete updates at a segment boundary.
  void settle(double t_s, double* ys, bool latch_root);
  bool cut_at_controller_sample(Integrator::Result res, double& tb, Controllers::Inputs& cut_inputs);
  bool end_of_step(Integrator::Result res, double tb, bool cut, const Controllers::Inputs& cut_inputs);
  bool on_root(double tb);
  // Handlers of the events in (t, tb].
  void on_step(double t, double tb);
  void on_imu_samples(std::int64_t tb_ns);
  void on_radar_samples(std::int64_t tb_ns);
  void on_gnss_samples(std::int64_t tb_ns);
  void on_balise_passages(double t, double tb);
  void on_cycle(std::int64_t tick_ns);
  void publish_tachometer_edges(std::int64_t tick_ns);
  double truth_brake_demand(const DriverCommand& c) const;
  // CAN frames: offered with their ready time, sent to the bus in ready order.
  void offer(std::uint32_t id, const CanPayload& pl, std::int64_t ready_ns);
  void release(std::int64_t until_ns);

  const PlantInput& in_;
  EventStream& out_;
  RunResult result_;
  const Track track_;
  // vehicle.model: the longitudinal model (default) or the full 3D model (vehicle3d_model.hpp).
  // The geometry (track.horizontal, track.vertical) and irregularities are built once in Track.
  const std::unique_ptr<VehicleModel> model_ptr_;
  VehicleModel& model_;
  Driver driver_;
  PlantSystem system_;
  const int n_;
  const std::int64_t cycle_ns_;
  const double s0_;  ///< driver.initial_position_m: y[0] is the track position s in both models
  std::vector<double> y_, ybuf_;
  Controllers controllers_;
  std::vector<Tachometer> tachos_;
  Imu imu_;
  CanBus bus_;
  std::vector<SensorFault> imu_faults_;
  std::unique_ptr<Radar> radar_;
  std::unique_ptr<Gnss> gnss_;
  std::unique_ptr<Btm> btm_;
  // Frames wait in the outbox until no later sample can be ready before them: the bus takes
  // them in ready order (ties in the order produced). Future samples are at t > tb, so a
  // frame ready by tb + the smallest sensor latency can go.
  std::vector<Outgoing> outbox_;
  std::uint64_t out_seq_ = 0;
  std::int64_t min_latency_ns_ = 0;
  std::vector<BalisePassage> passages_;           // this step's
  std::deque<odosil_lcm::balise_t> balise_truth_;  // published in time order with the CAN frames
  Integrator integ_;
  std::int64_t next_tick_ = 1;
  std::int64_t final_tick_ = -1;  // set when the last phase has finished
  std::int64_t last_tick_ns_ = 0;
  // Model outputs at an instant of the current step's dense output. The IMU (5 ms), radar
  // (40 ms) and truth (10 ms) grids often share an instant: computed once per instant and
  // step (the model's outputs are a pure function of t, y and the inputs), state in yout_.
  ModelOutputs mo_;
  std::vector<double> yout_;
  std::int64_t out_ns_ = -1;
  long step_id_ = 0, out_step_ = -1;
  // The solver stops at the end of the run. The longitudinal model also stops at every
  // controller sample; the full 3D model samples the controllers on the dense output instead
  // (a stop at every 10 ms sample cuts steps and makes CVODE redo its Newton matrix at each
  // change of step size) and restarts at the sample only when an input changed.
  const bool dense_samples_;
  std::vector<double> ycut_;  // state at a sample that cut the step
};

std::unique_ptr<VehicleModel> PlantRun::make_model(const PlantInput& in, const Track& track) {
  if (in.vehicle_model == VehicleModelKind::kFull3d)
    return std::make_unique<Vehicle3dModel>(in.vehicle, in.train, track, track.geometry(), in.vehicle3d,
                                            Vehicle3dSwitches(), in.imu.lever_arm_m);
  return std::make_unique<LongitudinalModel>(in.vehicle, in.train, track);
}

PlantRun::PlantRun(const PlantInput& in, EventStream& out)
    : in_(in),
      out_(out),
      track_(in.track),
      model_ptr_(make_model(in, track_)),
      model_(*model_ptr_),
      driver_(in.driver.phases),
      system_(model_, driver_),
      n_(model_.state_size()),
      cycle_ns_(static_cast<std::int64_t>(std::llround(in.cycle_s * 1e9))),
      s0_(in.driver.initial_position_m),
      y_(static_cast<std::size_t>(n_), 0.0),
      ybuf_(static_cast<std::size_t>(n_), 0.0),
      controllers_(in, model_),
      imu_(in.imu, static_cast<std::uint64_t>(in.seed)),
      bus_(in.can_bitrate_bps, in.can_faults, static_cast<std::uint64_t>(in.seed)),
      integ_(system_, n_, kRelTol, model_.abs_tolerances(), 0.5,
             in.vehicle_model == VehicleModelKind::kFull3d),  // structured solver (integrator.hpp)
      yout_(static_cast<std::size_t>(n_), 0.0),
      dense_samples_(in.vehicle_model == VehicleModelKind::kFull3d),
      ycut_(static_cast<std::size_t>(n_), 0.0) {
  publish_header();
  // Initial state: steady for the first phase's command.
  const double v0 = in.driver.initial_speed_mps;
  driver_.start_phase(0.0, v0);
  model_.initial_state(v0, driver_.command(0.0, v0, model_), y_.data());
  y_[0] = s0_;
  set_up_sensors();
}

void PlantRun::publish_header() {
  odosil_lcm::header_t h{};
  h.t_ns = 0;
  h.scenario = in_.scenario;
  h.seed = in_.seed;
  h.cycle_ns = cycle_ns_;
  h.producer = kProducer;
  out_.publish("ODOSIL_HEADER", 0, h);
}

/// Tachometers at the initial wheel angles; sensor errors and faults (sensor_params.hpp),
/// radar, BTM, GNSS (off unless configured).
void PlantRun::set_up_sensors() {
  for (const auto& tp : in_.tachometers)
    tachos_.emplace_back(tp.wheelset, tp.pulses_per_rev, model_.wheel_angle_index(tp.wheelset),
                         y_[static_cast<std::size_t>(model_.wheel_angle_index(tp.wheelset))]);
  using FS = SensorFault::Sensor;
  const std::uint64_t seed_u = static_cast<std::uint64_t>(in_.seed);
  for (std::size_t i = 0; i < tachos_.size(); ++i) {
    std::vector<SensorFault> tf;  // sensors tacho0, tacho1: tachometers[0], [1]
    if (i < 2) tf = faults_of(in_.sensor_faults, i == 0 ? FS::kTacho0 : FS::kTacho1);
    tachos_[i].set_faults(in_.tachometers[i].tooth_error_sigma_rad, in_.tachometers[i].tooth_error_max_rad, tf,
                          0 /* position: state 0 */, seed_u);
  }
  imu_faults_ = faults_of(in_.sensor_faults, FS::kImu);
  if (in_.radar.enabled)
    radar_ = std::make_unique<Radar>(in_.radar, in_.track.radar_surface, faults_of(in_.sensor_faults, FS::kRadar), seed_u);
  if (in_.gnss.enabled)
    gnss_ = std::make_unique<Gnss>(in_.gnss, in_.track.gnss_available, faults_of(in_.sensor_faults, FS::kGnss), seed_u);
  btm_ = std::make_unique<Btm>(in_.track.balises, in_.btm, faults_of(in_.sensor_faults, FS::kBtm), seed_u, y_[0]);
  min_latency_ns_ = imu_.latency_ns();
  if (radar_) min_latency_ns_ = std::min(min_latency_ns_, radar_->latency_ns());
  if (gnss_) min_latency_ns_ = std::min(min_latency_ns_, gnss_->latency_ns());
  if (!btm_->empty()) min_latency_ns_ = std::min(min_latency_ns_, btm_->latency_ns());
}

void PlantRun::offer(std::uint32_t id, const CanPayload& pl, std::int64_t ready_ns) {
  odosil_lcm::can_frame_t cf{};
  cf.bus = 0;
  cf.id = static_cast<std::int32_t>(id);
  cf.extended = false;
  cf.dlc = 8;
  for (int b = 0; b < 8; ++b) cf.data[b] = static_cast<std::int8_t>(pl[static_cast<std::size_t>(b)]);
  outbox_.push_back(Outgoing{ready_ns, out_seq_++, cf});
}

void PlantRun::release(std::int64_t until_ns) {
  std::stable_sort(outbox_.begin(), outbox_.end(), [](const Outgoing& a, const Outgoing& b) {
    return a.ready_ns != b.ready_ns ? a.ready_ns < b.ready_ns : a.seq < b.seq;
  });
  std::size_t m = 0;
  while (m < outbox_.size() && outbox_[m].ready_ns <= until_ns) {
    bus_.send(outbox_[m].frame, outbox_[m].ready_ns);  // t_ns: end of frame (can_bus.hpp)
    ++m;
  }
  outbox_.erase(outbox_.begin(), outbox_.begin() + static_cast<std::ptrdiff_t>(m));
}

const ModelOutputs& PlantRun::outputs_at(std::int64_t ts_ns) {
  if (ts_ns != out_ns_ || step_id_ != out_step_) {
    const double ts = static_cast<double>(ts_ns) * 1e-9;
    integ_.dky(ts, 0, yout_.data());
    model_.outputs(ts, yout_.data(), system_.command(yout_.data()), mo_);
    out_ns_ = ts_ns;
    out_step_ = step_id_;
  }
  return mo_;
}

void PlantRun::set_stop() {
  integ_.set_stop_time(dense_samples_ ? end_time_s() : std::min(end_time_s(), controllers_.next_sample_s()));
}

// Discrete updates at a segment boundary: phases whose condition already holds, and the
// standstill latch. Returns after deciding the mode for the next segment.
// latch_root: the latch root fired, i.e. the hold margin fell through zero: release even
// when the margin at the located root is 0 or a rounding above it (else the run stays
// latched for good: the root's direction is falling and the margin only falls further).
void PlantRun::settle(double t_s, double* ys, bool latch_root) {
  bool released = false;
  for (int guard = 0; guard < 4; ++guard) {
    // A reversal at rest flips the handle here and stays current (Driver::condition_met).
    while (!driver_.finished() && driver_.met_at_start(t_s, ys[0], ys[2], model_)) driver_.condition_met(t_s, ys[2]);
    const DriverCommand cmd = system_.command(ys);
    bool changed = false;
    if (model_.latched()) {
      if (model_.hold_margin_N(ys, cmd) < 0.0 || latch_root) { model_.release(); released = changed = true; }
    } else if (!released && std::fabs(ys[2]) <= model_.standstill_speed_mps() && model_.hold_margin_N(ys, cmd) > 0.0) {
      model_.latch(ys);
      changed = true;
    }
    if (!changed) break;
  }
  if (driver_.finished() && final_tick_ < 0) {
    // Hold the last command to the end of the cycle containing t_s (on the ns grid).
    const std::int64_t t_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    final_tick_ = std::max<std::int64_t>((t_ns + cycle_ns_ - 1) / cycle_ns_, next_tick_ - 1);
    if (final_tick_ < 1) final_tick_ = 1;  // a stream has at least one cycle
    system_.finishing_ = true;
  }
}

// Full 3D model: the controller samples in (t, tb] on the dense output, in time order; the
// first one that changes an input ends the step there (tb = its instant, state ycut_): the
// rest of the step is dropped and the solver restarts from that instant (end_of_step), with
// the new inputs; the events up to that instant still see the old ones (as with a stop at the
// sample). A sample at a root's instant is taken by the root's handling.
bool PlantRun::cut_at_controller_sample(Integrator::Result res, double& tb, Controllers::Inputs& cut_inputs) {
  bool cut = false;
  while (dense_samples_ && !cut && controllers_.next_sample_s() <= tb && controllers_.next_sample_s() < end_time_s() &&
         !(res == Integrator::Result::kRoot && controllers_.next_sample_s() == tb)) {
    const double ts = controllers_.next_sample_s();
    integ_.dky(ts, 0, ycut_.data());
    const Controllers::Inputs before = controllers_.inputs();
    if (controllers_.sample(ts, ycut_.data(), system_.command(ycut_.data()))) {
      cut = true;
      tb = ts;
      cut_inputs = controllers_.inputs();
      controllers_.apply(before);
    }
  }
  return cut;
}

// Events in (t, tb] from the dense output of the last step.
void PlantRun::on_step(double t, double tb) {
  for (auto& tach : tachos_) tach.scan(integ_, t, tb);
  // Everything is assigned on the integer-ns grid: an instant belongs to (t, tb] when its
  // ns value is <= round(tb * 1e9).
  const std::int64_t tb_ns = static_cast<std::int64_t>(std::llround(tb * 1e9));
  on_imu_samples(tb_ns);
  on_radar_samples(tb_ns);
  on_gnss_samples(tb_ns);
  on_balise_passages(t, tb);
  release(tb_ns + min_latency_ns_);
  // Cycles that end in (t, tb].
  while (next_tick_ * cycle_ns_ <= tb_ns && (final_tick_ < 0 || next_tick_ <= final_tick_)) on_cycle(next_tick_ * cycle_ns_);
}

void PlantRun::on_imu_samples(std::int64_t tb_ns) {
  while (imu_.next_sample_ns() <= tb_ns) {
    const std::int64_t ts_ns = imu_.next_sample_ns();
    const double ts = static_cast<double>(ts_ns) * 1e-9;
    const ModelOutputs& mo = outputs_at(ts_ns);
    double f_in[3] = {mo.specific_force_mps2[0], mo.specific_force_mps2[1], mo.specific_force_mps2[2]};
    double w_in[3] = {mo.rate_rps[0], mo.rate_rps[1], mo.rate_rps[2]};
    bool outage = false;
    for (const SensorFault& f : imu_faults_) {
      if (!f.active(ts, mo.s_m)) continue;
      if (f.kind == SensorFault::Kind::kOutage) outage = true;
      if (f.kind == SensorFault::Kind::kBiasStep)
        for (int a = 0; a < 3; ++a) { f_in[a] += f.accel_bias_mps2[a]; w_in[a] += f.gyro_bias_rps[a]; }
    }
    CanPayload accel, gyro;
    imu_.sample(f_in, w_in, accel, gyro);  // sampled in an outage too: the noise stream stays the same
    if (!outage) {
      offer(kImuAccelId, accel, ts_ns + imu_.latency_ns());  // ready after the IMU latency
      offer(kImuGyroId, gyro, ts_ns + imu_.latency_ns());
    }
  }
}

void PlantRun::on_radar_samples(std::int64_t tb_ns) {
  while (radar_ && radar_->next_sample_ns() <= tb_ns) {
    const std::int64_t ts_ns = radar_->next_sample_ns();
    const ModelOutputs& mo = outputs_at(ts_ns);
    CanPayload frame;
    // carbody pitch relative to the ground under it (the longitudinal model: 0)
    if (radar_->sample(mo.s_m, mo.v_mps, mo.attitude_rad[1] - track_.gradient_rad(mo.s_m), frame))
      offer(kRadarSpeedId, frame, ts_ns + radar_->latency_ns());
  }
}

void PlantRun::on_gnss_samples(std::int64_t tb_ns) {
  while (gnss_ && gnss_->next_sample_ns() <= tb_ns) {
    const std::int64_t ts_ns = gnss_->next_sample_ns();
    const ModelOutputs& mo = outputs_at(ts_ns);
    CanPayload frame;
    if (gnss_->sample(mo.s_m, mo.v_mps, frame)) offer(kGnssPvtId, frame, ts_ns + gnss_->latency_ns());
  }
}

void PlantRun::on_balise_passages(double t, double tb) {
  if (btm_->empty()) return;
  passages_.clear();
  btm_->scan(t, tb, [&](double tq) { integ_.dky(tq, 0, ybuf_.data()); return model_.position_m(ybuf_.data()); },
             passages_);
  for (const BalisePassage& bp : passages_) {
    const std::int64_t td_ns = static_cast<std::int64_t>(std::llround(bp.t_s * 1e9));
    if (bp.frame) offer(kBtmBaliseId, btm_->frame(bp), td_ns + btm_->latency_ns());
    odosil_lcm::balise_t b{};
    b.t_ns = td_ns;
    b.group_id = bp.group.group_id;
    b.position_m = bp.group.position_m;
    b.accuracy_m = bp.group.accuracy_m;
    b.detection_s_m = bp.detected_s_m;
    b.frame_sent = bp.frame;
    balise_truth_.push_back(b);
  }
}

/// The end of cycle next_tick_ at tick_ns: its CAN frames (with the balise truth in time
/// order), one git_edges_t per tachometer, truth_t, tick_t.
void PlantRun::on_cycle(std::int64_t tick_ns) {
  bus_.deliver_until(tick_ns, [&](const odosil_lcm::can_frame_t& cf) {
    while (!balise_truth_.empty() && balise_truth_.front().t_ns <= cf.t_ns) {
      out_.publish("ODOSIL_BALISE", balise_truth_.front().t_ns, balise_truth_.front());
      balise_truth_.pop_front();
    }
    out_.publish("ODOSIL_CAN0", cf.t_ns, cf);
  });
  while (!balise_truth_.empty() && balise_truth_.front().t_ns <= tick_ns) {
    out_.publish("ODOSIL_BALISE", balise_truth_.front().t_ns, balise_truth_.front());
    balise_truth_.pop_front();
  }
  publish_tachometer_edges(tick_ns);
  const ModelOutputs& mo = outputs_at(tick_ns);
  odosil_lcm::truth_t tr = truth_to_lcm(tick_ns, next_tick_, s0_, mo, model_.num_wheelsets(),
                                        truth_brake_demand(system_.command(yout_.data())));
  tr.wsp_state.resize(static_cast<std::size_t>(model_.num_wheelsets()));
  tr.anti_slip_factor.resize(static_cast<std::size_t>(model_.num_wheelsets()));
  for (int w = 0; w < model_.num_wheelsets(); ++w) {
    tr.wsp_state[static_cast<std::size_t>(w)] = controllers_.wsp_state(w);
    tr.anti_slip_factor[static_cast<std::size_t>(w)] = model_.torque_factor(w);
  }
  out_.publish("ODOSIL_TRUTH", tick_ns, tr);
  odosil_lcm::tick_t tick{};
  tick.t_ns = tick_ns;
  tick.cycle = next_tick_;
  out_.publish("ODOSIL_TICK", tick_ns, tick);
  last_tick_ns_ = tick_ns;
  result_.cycles = next_tick_;
  ++next_tick_;
}

void PlantRun::publish_tachometer_edges(std::int64_t tick_ns) {
  for (std::size_t i = 0; i < tachos_.size(); ++i) {
    auto& pend = tachos_[i].pending();
    odosil_lcm::git_edges_t g{};
    g.t_ns = tick_ns;
    g.tacho = static_cast<std::int8_t>(i);
    std::size_t m = 0;
    while (m < pend.size() && pend[m].t_ns <= tick_ns) ++m;
    g.n = static_cast<std::int32_t>(m);
    g.edge_t_ns.resize(m);
    g.edge.resize(m);
    for (std::size_t e = 0; e < m; ++e) {
      // An edge cannot belong to a cycle already closed (ns rounding at a boundary).
      g.edge_t_ns[e] = pend[e].t_ns > last_tick_ns_ ? pend[e].t_ns : last_tick_ns_ + 1;
      g.edge[e] = static_cast<std::int8_t>(pend[e].code);
    }
    pend.erase(pend.begin(), pend.begin() + static_cast<std::ptrdiff_t>(m));
    out_.publish("ODOSIL_GIT", tick_ns, g);
  }
}

/// truth_t.brake_demand: the demand, in emergency the emergency pressure's share of service.
double PlantRun::truth_brake_demand(const DriverCommand& c) const {
  const BrakeParams& b = in_.vehicle.brake;
  return c.emergency ? (b.service_pressure_Pa > 0.0 ? b.emergency_pressure_Pa / b.service_pressure_Pa : 1.0)
                     : c.brake_demand;
}

/// What the discrete parts do at the end of a step at tb; false ends the run.
bool PlantRun::end_of_step(Integrator::Result res, double tb, bool cut, const Controllers::Inputs& cut_inputs) {
  if (final_tick_ >= 0 && next_tick_ > final_tick_) return false;  // done
  if ((cut ? ycut_[0] : integ_.y()[0]) > track_.length_m()) {
    result_.exit_code = 1;
    result_.message = "the train ran past the end of the track (track.length_m = " +
                      std::to_string(track_.length_m()) + " m)";
    return false;
  }
  if (cut) {  // an input changed at tb (a controller sample inside the step)
    controllers_.apply(cut_inputs);
    integ_.reset(tb, ycut_.data(), system_.directions());
    set_stop();
    return true;
  }
  if (res == Integrator::Result::kStop && tb == controllers_.next_sample_s() && tb < end_time_s()) {
    for (int i = 0; i < n_; ++i) y_[static_cast<std::size_t>(i)] = integ_.y()[i];
    if (controllers_.sample(tb, y_.data(), system_.command(y_.data())))
      integ_.reset(tb, y_.data(), system_.directions());
    set_stop();
    return true;
  }
  if (res == Integrator::Result::kStop && final_tick_ < 0) {
    if (in_.end_at_max_duration) {
      result_.message = "ended at max_duration_s before the last phase ended (switches.end_at_max_duration)";
    } else {
      result_.exit_code = 1;
      result_.message = "max_duration_s reached before the last phase ended";
    }
    return false;
  }
  if (res == Integrator::Result::kRoot) return on_root(tb);
  return true;
}

/// A root at tb: a phase's `until` condition (next phase, or a reversal's flip at rest) or
/// the standstill latch; false when the run finished on an emitted tick.
bool PlantRun::on_root(double tb) {
  const std::vector<int> fired = integ_.roots_found();
  for (int i = 0; i < n_; ++i) y_[static_cast<std::size_t>(i)] = integ_.y()[i];
  bool changed = false;
  if (fired[kRootUntil] != 0 && !driver_.finished() && !system_.finishing_) {
    driver_.condition_met(tb, y_[2]);  // next phase, or a reversal's flip at rest
    changed = true;
  }
  const bool was_latched = model_.latched();
  const bool was_finishing = system_.finishing_;
  if (fired[kRootLatch] != 0 || changed) settle(tb, y_.data(), fired[kRootLatch] != 0 && was_latched);
  changed = changed || was_latched != model_.latched() || was_finishing != system_.finishing_;
  if (final_tick_ >= 0 && next_tick_ > final_tick_) return false;  // finished on an emitted tick
  if (controllers_.next_sample_s() <= tb)  // a sample due at the root's instant
    changed = controllers_.sample(tb, y_.data(), system_.command(y_.data())) || changed;
  if (changed) integ_.reset(tb, y_.data(), system_.directions());
  set_stop();
  return true;
}

RunResult PlantRun::execute(bool progress) {
  settle(0.0, y_.data(), false);
  if (controllers_.next_sample_s() <= 0.0) controllers_.sample(0.0, y_.data(), system_.command(y_.data()));
  integ_.reset(0.0, y_.data(), system_.directions());
  set_stop();
  double t = 0.0;
  double next_progress_s = 10.0;
  for (;;) {
    const Integrator::Result res = integ_.step();
    double tb = integ_.t();
    ++step_id_;
    Controllers::Inputs cut_inputs;
    const bool cut = cut_at_controller_sample(res, tb, cut_inputs);
    on_step(t, tb);
    t = tb;
    result_.simulated_s = t;
    if (progress && t >= next_progress_s) {
      std::fprintf(stderr, "odosil-plant: t = %.1f s, s = %.1f m, v = %.2f km/h, phase %zu\n", t,
                   integ_.y()[0], integ_.y()[2] * 3.6, driver_.phase_index());
      next_progress_s += 10.0;
    }
    if (!end_of_step(res, tb, cut, cut_inputs)) break;
  }
  out_.flush();
  result_.solver_steps = integ_.num_steps();
  for (const auto& tach : tachos_) result_.edges += tach.total_edges();
  return result_;
}

}  // namespace

RunResult run_simulation(const PlantInput& in, EventStream& out, bool progress) {
  PlantRun run(in, out);
  return run.execute(progress);
}

}  // namespace odosil::plant
