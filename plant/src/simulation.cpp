#include "odosil/plant/simulation.hpp"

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

#include "odosil/plant/balise.hpp"
#include "odosil/plant/can_bus.hpp"
#include "odosil/plant/driver.hpp"
#include "odosil/plant/gnss.hpp"
#include "odosil/plant/imu.hpp"
#include "odosil/plant/integrator.hpp"
#include "odosil/plant/longitudinal_model.hpp"
#include "odosil/plant/radar.hpp"
#include "odosil/plant/tachometer.hpp"
#include "odosil/plant/track.hpp"
#include "odosil/plant/track_geometry.hpp"
#include "odosil/plant/vehicle3d_model.hpp"
#include "odosil/plant/wsp.hpp"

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

}  // namespace

RunResult run_simulation(const PlantInput& in, EventStream& out, bool progress) {
  RunResult result;
  const Track track(in.track);
  // vehicle.model: the longitudinal model (default) or the full 3D model (vehicle3d_model.hpp).
  // The geometry (track.horizontal, track.vertical) and irregularities are built once in Track.
  std::unique_ptr<VehicleModel> model_ptr;
  if (in.vehicle_model == VehicleModelKind::kFull3d) {
    model_ptr = std::make_unique<Vehicle3dModel>(in.vehicle, in.train, track, track.geometry(), in.vehicle3d,
                                                 Vehicle3dSwitches(), in.imu.lever_arm_m);
  } else {
    model_ptr = std::make_unique<LongitudinalModel>(in.vehicle, in.train, track);
  }
  VehicleModel& model = *model_ptr;
  Driver driver(in.driver.phases);
  PlantSystem system(model, driver);
  const int n = model.state_size();
  const std::int64_t cycle_ns = static_cast<std::int64_t>(std::llround(in.cycle_s * 1e9));
  auto tick_time_s = [&](std::int64_t k) { return static_cast<double>(k * cycle_ns) * 1e-9; };

  // Header.
  {
    odosil_lcm::header_t h{};
    h.t_ns = 0;
    h.scenario = in.scenario;
    h.seed = in.seed;
    h.cycle_ns = cycle_ns;
    h.producer = kProducer;
    out.publish("ODOSIL_HEADER", 0, h);
  }

  // Initial state: steady for the first phase's command.
  std::vector<double> y(static_cast<std::size_t>(n), 0.0), ybuf(static_cast<std::size_t>(n), 0.0);
  const double v0 = in.driver.initial_speed_mps;
  driver.start_phase(0.0, v0);
  Controllers controllers(in, model);
  model.initial_state(v0, driver.command(0.0, v0, model), y.data());
  // driver.initial_position_m: y[0] is the track position s in both models (their headers).
  const double s0 = in.driver.initial_position_m;
  y[0] = s0;

  std::vector<Tachometer> tachos;
  for (const auto& tp : in.tachometers)
    tachos.emplace_back(tp.wheelset, tp.pulses_per_rev, model.wheel_angle_index(tp.wheelset),
                        y[static_cast<std::size_t>(model.wheel_angle_index(tp.wheelset))]);
  Imu imu(in.imu, static_cast<std::uint64_t>(in.seed));
  CanBus bus(in.can_bitrate_bps, in.can_faults, static_cast<std::uint64_t>(in.seed));

  // Sensor errors and faults (sensor_params.hpp), radar, BTM, GNSS (off unless configured).
  using FS = SensorFault::Sensor;
  const std::uint64_t seed_u = static_cast<std::uint64_t>(in.seed);
  for (std::size_t i = 0; i < tachos.size(); ++i) {
    std::vector<SensorFault> tf;  // sensors tacho0, tacho1: tachometers[0], [1]
    if (i < 2) tf = faults_of(in.sensor_faults, i == 0 ? FS::kTacho0 : FS::kTacho1);
    tachos[i].set_faults(in.tachometers[i].tooth_error_sigma_rad, in.tachometers[i].tooth_error_max_rad, tf,
                         0 /* position: state 0 */, seed_u);
  }
  const std::vector<SensorFault> imu_faults = faults_of(in.sensor_faults, FS::kImu);
  std::unique_ptr<Radar> radar;
  if (in.radar.enabled) radar = std::make_unique<Radar>(in.radar, in.track.radar_surface, faults_of(in.sensor_faults, FS::kRadar), seed_u);
  std::unique_ptr<Gnss> gnss;
  if (in.gnss.enabled) gnss = std::make_unique<Gnss>(in.gnss, in.track.gnss_available, faults_of(in.sensor_faults, FS::kGnss), seed_u);
  Btm btm(in.track.balises, in.btm, faults_of(in.sensor_faults, FS::kBtm), seed_u, y[0]);
  // Frames wait in the outbox until no later sample can be ready before them: the bus takes
  // them in ready order (ties in the order produced). Future samples are at t > tb, so a
  // frame ready by tb + the smallest sensor latency can go.
  struct Outgoing { std::int64_t ready_ns; std::uint64_t seq; odosil_lcm::can_frame_t frame; };
  std::vector<Outgoing> outbox;
  std::uint64_t out_seq = 0;
  std::int64_t min_latency_ns = imu.latency_ns();
  if (radar) min_latency_ns = std::min(min_latency_ns, radar->latency_ns());
  if (gnss) min_latency_ns = std::min(min_latency_ns, gnss->latency_ns());
  if (!btm.empty()) min_latency_ns = std::min(min_latency_ns, btm.latency_ns());
  auto offer = [&](std::uint32_t id, const CanPayload& pl, std::int64_t ready_ns) {
    odosil_lcm::can_frame_t cf{};
    cf.bus = 0;
    cf.id = static_cast<std::int32_t>(id);
    cf.extended = false;
    cf.dlc = 8;
    for (int b = 0; b < 8; ++b) cf.data[b] = static_cast<std::int8_t>(pl[static_cast<std::size_t>(b)]);
    outbox.push_back(Outgoing{ready_ns, out_seq++, cf});
  };
  auto release = [&](std::int64_t until_ns) {
    std::stable_sort(outbox.begin(), outbox.end(), [](const Outgoing& a, const Outgoing& b) {
      return a.ready_ns != b.ready_ns ? a.ready_ns < b.ready_ns : a.seq < b.seq;
    });
    std::size_t m = 0;
    while (m < outbox.size() && outbox[m].ready_ns <= until_ns) {
      bus.send(outbox[m].frame, outbox[m].ready_ns);  // t_ns: end of frame (can_bus.hpp)
      ++m;
    }
    outbox.erase(outbox.begin(), outbox.begin() + static_cast<std::ptrdiff_t>(m));
  };
  std::vector<BalisePassage> passages;      // this step's
  std::deque<odosil_lcm::balise_t> balise_truth;  // published in time order with the CAN frames

  Integrator integ(system, n, kRelTol, model.abs_tolerances(), 0.5,
                  in.vehicle_model == VehicleModelKind::kFull3d);  // structured solver (integrator.hpp)
  double t = 0.0;
  std::int64_t next_tick = 1;
  std::int64_t final_tick = -1;  // set when the last phase has finished
  std::int64_t last_tick_ns = 0;
  ModelOutputs mo;
  // Model outputs at an instant of the current step's dense output. The IMU (5 ms), radar
  // (40 ms) and truth (10 ms) grids often share an instant: computed once per instant and
  // step (the model's outputs are a pure function of t, y and the inputs), state in yout.
  std::vector<double> yout(static_cast<std::size_t>(n), 0.0);
  std::int64_t out_ns = -1;
  long step_id = 0, out_step = -1;
  auto outputs_at = [&](std::int64_t ts_ns) -> const ModelOutputs& {
    if (ts_ns != out_ns || step_id != out_step) {
      const double ts = static_cast<double>(ts_ns) * 1e-9;
      integ.dky(ts, 0, yout.data());
      model.outputs(ts, yout.data(), system.command(yout.data()), mo);
      out_ns = ts_ns;
      out_step = step_id;
    }
    return mo;
  };

  // Discrete updates at a segment boundary: phases whose condition already holds, and the
  // standstill latch. Returns after deciding the mode for the next segment.
  // latch_root: the latch root fired, i.e. the hold margin fell through zero: release even
  // when the margin at the located root is 0 or a rounding above it (else the run stays
  // latched for good: the root's direction is falling and the margin only falls further).
  auto settle = [&](double t_s, double* ys, bool latch_root) {
    bool released = false;
    for (int guard = 0; guard < 4; ++guard) {
      // A reversal at rest flips the handle here and stays current (Driver::condition_met).
      while (!driver.finished() && driver.met_at_start(t_s, ys[0], ys[2], model)) driver.condition_met(t_s, ys[2]);
      const DriverCommand cmd = system.command(ys);
      bool changed = false;
      if (model.latched()) {
        if (model.hold_margin_N(ys, cmd) < 0.0 || latch_root) { model.release(); released = changed = true; }
      } else if (!released && std::fabs(ys[2]) <= model.standstill_speed_mps() && model.hold_margin_N(ys, cmd) > 0.0) {
        model.latch(ys);
        changed = true;
      }
      if (!changed) break;
    }
    if (driver.finished() && final_tick < 0) {
      // Hold the last command to the end of the cycle containing t_s (on the ns grid).
      const std::int64_t t_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
      final_tick = std::max<std::int64_t>((t_ns + cycle_ns - 1) / cycle_ns, next_tick - 1);
      if (final_tick < 1) final_tick = 1;  // a stream has at least one cycle
      system.finishing_ = true;
    }
  };

  settle(0.0, y.data(), false);
  if (controllers.next_sample_s() <= 0.0) controllers.sample(0.0, y.data(), system.command(y.data()));
  integ.reset(0.0, y.data(), system.directions());
  // The solver stops at the end of the run. The longitudinal model also stops at every
  // controller sample; the full 3D model samples the controllers on the dense output instead
  // (a stop at every 10 ms sample cuts steps and makes CVODE redo its Newton matrix at each
  // change of step size) and restarts at the sample only when an input changed.
  const bool dense_samples = in.vehicle_model == VehicleModelKind::kFull3d;
  std::vector<double> ycut(static_cast<std::size_t>(n), 0.0);  // state at a sample that cut the step
  auto end_time_s = [&]() { return final_tick < 0 ? in.max_duration_s : tick_time_s(final_tick); };
  auto set_stop = [&]() {
    integ.set_stop_time(dense_samples ? end_time_s() : std::min(end_time_s(), controllers.next_sample_s()));
  };
  set_stop();
  double next_progress_s = 10.0;

  for (;;) {
    const Integrator::Result res = integ.step();
    double tb = integ.t();
    ++step_id;
    // Full 3D model: the controller samples in (t, tb] on the dense output, in time order; the
    // first one that changes an input ends the step there (tb = its instant, state ycut): the
    // rest of the step is dropped and the solver restarts from that instant below, with the
    // new inputs; the events up to that instant still see the old ones (as with a stop at the
    // sample). A sample at a root's instant is taken by the root's handling.
    bool cut = false;
    Controllers::Inputs cut_inputs;
    while (dense_samples && !cut && controllers.next_sample_s() <= tb && controllers.next_sample_s() < end_time_s() &&
           !(res == Integrator::Result::kRoot && controllers.next_sample_s() == tb)) {
      const double ts = controllers.next_sample_s();
      integ.dky(ts, 0, ycut.data());
      const Controllers::Inputs before = controllers.inputs();
      if (controllers.sample(ts, ycut.data(), system.command(ycut.data()))) {
        cut = true;
        tb = ts;
        cut_inputs = controllers.inputs();
        controllers.apply(before);
      }
    }

    // Events in (t, tb] from the dense output of the last step.
    for (auto& tach : tachos) tach.scan(integ, t, tb);
    // Everything is assigned on the integer-ns grid: an instant belongs to (t, tb] when its
    // ns value is <= round(tb * 1e9).
    const std::int64_t tb_ns = static_cast<std::int64_t>(std::llround(tb * 1e9));
    while (imu.next_sample_ns() <= tb_ns) {
      const std::int64_t ts_ns = imu.next_sample_ns();
      const double ts = static_cast<double>(ts_ns) * 1e-9;
      outputs_at(ts_ns);
      double f_in[3] = {mo.specific_force_mps2[0], mo.specific_force_mps2[1], mo.specific_force_mps2[2]};
      double w_in[3] = {mo.rate_rps[0], mo.rate_rps[1], mo.rate_rps[2]};
      bool outage = false;
      for (const SensorFault& f : imu_faults) {
        if (!f.active(ts, mo.s_m)) continue;
        if (f.kind == SensorFault::Kind::kOutage) outage = true;
        if (f.kind == SensorFault::Kind::kBiasStep)
          for (int a = 0; a < 3; ++a) { f_in[a] += f.accel_bias_mps2[a]; w_in[a] += f.gyro_bias_rps[a]; }
      }
      CanPayload accel, gyro;
      imu.sample(f_in, w_in, accel, gyro);  // sampled in an outage too: the noise stream stays the same
      if (!outage) {
        offer(kImuAccelId, accel, ts_ns + imu.latency_ns());  // ready after the IMU latency
        offer(kImuGyroId, gyro, ts_ns + imu.latency_ns());
      }
    }
    while (radar && radar->next_sample_ns() <= tb_ns) {
      const std::int64_t ts_ns = radar->next_sample_ns();
      outputs_at(ts_ns);
      CanPayload frame;
      // carbody pitch relative to the ground under it (the longitudinal model: 0)
      if (radar->sample(mo.s_m, mo.v_mps, mo.attitude_rad[1] - track.gradient_rad(mo.s_m), frame))
        offer(kRadarSpeedId, frame, ts_ns + radar->latency_ns());
    }
    while (gnss && gnss->next_sample_ns() <= tb_ns) {
      const std::int64_t ts_ns = gnss->next_sample_ns();
      outputs_at(ts_ns);
      CanPayload frame;
      if (gnss->sample(mo.s_m, mo.v_mps, frame)) offer(kGnssPvtId, frame, ts_ns + gnss->latency_ns());
    }
    if (!btm.empty()) {
      passages.clear();
      btm.scan(t, tb, [&](double tq) { integ.dky(tq, 0, ybuf.data()); return model.position_m(ybuf.data()); },
               passages);
      for (const BalisePassage& bp : passages) {
        const std::int64_t td_ns = static_cast<std::int64_t>(std::llround(bp.t_s * 1e9));
        if (bp.frame) offer(kBtmBaliseId, btm.frame(bp), td_ns + btm.latency_ns());
        odosil_lcm::balise_t b{};
        b.t_ns = td_ns;
        b.group_id = bp.group.group_id;
        b.position_m = bp.group.position_m;
        b.accuracy_m = bp.group.accuracy_m;
        b.detection_s_m = bp.detected_s_m;
        b.frame_sent = bp.frame;
        balise_truth.push_back(b);
      }
    }
    release(tb_ns + min_latency_ns);

    // Cycles that end in (t, tb].
    while (next_tick * cycle_ns <= tb_ns && (final_tick < 0 || next_tick <= final_tick)) {
      const std::int64_t tick_ns = next_tick * cycle_ns;
      bus.deliver_until(tick_ns, [&](const odosil_lcm::can_frame_t& cf) {
        while (!balise_truth.empty() && balise_truth.front().t_ns <= cf.t_ns) {
          out.publish("ODOSIL_BALISE", balise_truth.front().t_ns, balise_truth.front());
          balise_truth.pop_front();
        }
        out.publish("ODOSIL_CAN0", cf.t_ns, cf);
      });
      while (!balise_truth.empty() && balise_truth.front().t_ns <= tick_ns) {
        out.publish("ODOSIL_BALISE", balise_truth.front().t_ns, balise_truth.front());
        balise_truth.pop_front();
      }
      for (std::size_t i = 0; i < tachos.size(); ++i) {
        auto& pend = tachos[i].pending();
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
          g.edge_t_ns[e] = pend[e].t_ns > last_tick_ns ? pend[e].t_ns : last_tick_ns + 1;
          g.edge[e] = static_cast<std::int8_t>(pend[e].code);
        }
        pend.erase(pend.begin(), pend.begin() + static_cast<std::ptrdiff_t>(m));
        out.publish("ODOSIL_GIT", tick_ns, g);
      }
      outputs_at(tick_ns);
      odosil_lcm::truth_t tr{};
      tr.t_ns = tick_ns;
      tr.cycle = next_tick;
      tr.s_m = mo.s_m - s0;  // displacement since the start (mo.s_m: track position)
      tr.path_m = mo.path_m;
      tr.v_mps = mo.v_mps;
      tr.a_mps2 = mo.a_mps2;
      tr.n_wheelsets = static_cast<std::int8_t>(model.num_wheelsets());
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
      {
        const DriverCommand c = system.command(yout.data());
        tr.brake_demand = c.emergency ? (in.vehicle.brake.service_pressure_Pa > 0.0
                                             ? in.vehicle.brake.emergency_pressure_Pa / in.vehicle.brake.service_pressure_Pa
                                             : 1.0)
                                      : c.brake_demand;
      }
      tr.distributor_pressure_pa = mo.distributor_pressure_Pa;
      tr.brake_cylinder_pressure_pa = mo.cylinder_pressure_Pa;
      tr.wsp_state.resize(static_cast<std::size_t>(model.num_wheelsets()));
      tr.anti_slip_factor.resize(static_cast<std::size_t>(model.num_wheelsets()));
      for (int w = 0; w < model.num_wheelsets(); ++w) {
        tr.wsp_state[static_cast<std::size_t>(w)] = controllers.wsp_state(w);
        tr.anti_slip_factor[static_cast<std::size_t>(w)] = model.torque_factor(w);
      }
      out.publish("ODOSIL_TRUTH", tick_ns, tr);
      odosil_lcm::tick_t tick{};
      tick.t_ns = tick_ns;
      tick.cycle = next_tick;
      out.publish("ODOSIL_TICK", tick_ns, tick);
      last_tick_ns = tick_ns;
      result.cycles = next_tick;
      ++next_tick;
    }
    t = tb;
    result.simulated_s = t;
    if (progress && t >= next_progress_s) {
      std::fprintf(stderr, "odosil-plant: t = %.1f s, s = %.1f m, v = %.2f km/h, phase %zu\n", t,
                   integ.y()[0], integ.y()[2] * 3.6, driver.phase_index());
      next_progress_s += 10.0;
    }

    if (final_tick >= 0 && next_tick > final_tick) break;  // done
    if ((cut ? ycut[0] : integ.y()[0]) > track.length_m()) {
      result.exit_code = 1;
      result.message = "the train ran past the end of the track (track.length_m = " +
                       std::to_string(track.length_m()) + " m)";
      break;
    }
    if (cut) {  // an input changed at tb (a controller sample inside the step)
      controllers.apply(cut_inputs);
      integ.reset(tb, ycut.data(), system.directions());
      set_stop();
      continue;
    }
    if (res == Integrator::Result::kStop && tb == controllers.next_sample_s() && tb < end_time_s()) {
      for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = integ.y()[i];
      if (controllers.sample(tb, y.data(), system.command(y.data())))
        integ.reset(tb, y.data(), system.directions());
      set_stop();
      continue;
    }
    if (res == Integrator::Result::kStop && final_tick < 0) {
      result.exit_code = 1;
      result.message = "max_duration_s reached before the last phase ended";
      break;
    }
    if (res == Integrator::Result::kRoot) {
      const std::vector<int> fired = integ.roots_found();
      for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = integ.y()[i];
      bool changed = false;
      if (fired[kRootUntil] != 0 && !driver.finished() && !system.finishing_) {
        driver.condition_met(tb, y[2]);  // next phase, or a reversal's flip at rest
        changed = true;
      }
      const bool was_latched = model.latched();
      const bool was_finishing = system.finishing_;
      if (fired[kRootLatch] != 0 || changed) settle(tb, y.data(), fired[kRootLatch] != 0 && was_latched);
      changed = changed || was_latched != model.latched() || was_finishing != system.finishing_;
      if (final_tick >= 0 && next_tick > final_tick) break;  // finished on an emitted tick
      if (controllers.next_sample_s() <= tb)  // a sample due at the root's instant
        changed = controllers.sample(tb, y.data(), system.command(y.data())) || changed;
      if (changed) integ.reset(tb, y.data(), system.directions());
      set_stop();
    }
  }
  out.flush();
  result.solver_steps = integ.num_steps();
  for (const auto& tach : tachos) result.edges += tach.total_edges();
  return result;
}

}  // namespace odosil::plant
