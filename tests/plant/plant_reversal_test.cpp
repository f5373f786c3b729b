// The driver's direction handle (issue #15, item 1): a reversal phase brakes a moving train to
// rest at full service, flips the direction of travel at rest and holds the brake; traction
// then pulls towards B. Checked against closed forms and against the parity of the laws of
// motion (on a level track without resistance a reversed run is the mirror image of the
// forward one), on both vehicle models, through the whole plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "plant_test_support.hpp"

namespace odosil::plant::test {
namespace {

constexpr double kR = 0.46;  // wheel radius of the fixture [m]

nlohmann::json phase(const std::string& mode, const nlohmann::json& until) {
  return {{"mode", mode}, {"until", until}};
}
nlohmann::json traction(double effort, const nlohmann::json& until) {
  return {{"mode", "traction"}, {"effort", effort}, {"until", until}};
}
nlohmann::json brake(double demand, const nlohmann::json& until) {
  return {{"mode", "brake"}, {"demand", demand}, {"until", until}};
}
nlohmann::json dur(double s) { return {{"duration_s", s}}; }
nlohmann::json standstill() { return {{"standstill", true}}; }

// One stream per process: ctest runs each test in a process of its own, in parallel.
PlantRun run_named(const nlohmann::json& in, const std::string& name) {
  return run(in, name + "_" + std::to_string(::getpid()));
}

double t_of(const odosil_lcm::truth_t& t) { return 1e-9 * static_cast<double>(t.t_ns); }

// m_eq = m + sum J_eq/r^2 [kg] of the input (vehicle, trailing train, rotating masses).
double equivalent_mass_kg(const nlohmann::json& in) {
  const auto& tr = in["vehicle"]["traction"];
  const double j_drive = tr["motor_inertia_kgm2"].get<double>() * std::pow(tr["gear_ratio"].get<double>(), 2);
  double m = in["vehicle"]["mass_kg"].get<double>() + in["train"]["trailing_mass_kg"].get<double>();
  for (const auto& w : in["vehicle"]["wheelsets"]) {
    const double r = 0.5 * w["wheel_diameter_m"].get<double>();
    m += (w["inertia_kgm2"].get<double>() + (w["powered"].get<bool>() ? j_drive : 0.0)) / (r * r);
  }
  return m;
}

// Brake torque of a cylinder pressure, constant pad friction: T = mu_pad k_clamp p r_f [N m].
double brake_torque_Nm(const nlohmann::json& in, double p_Pa) {
  const auto& b = in["vehicle"]["brake"];
  return b["pad_mu"].get<double>() * b["clamp_force_per_pressure_N_per_Pa"].get<double>() * p_Pa *
         b["friction_radius_m"].get<double>();
}

// Quadrature decoding, independent of the plant: the Gray sequence (A, B) = 00, 10, 11, 01
// is one count up each (A leads B: towards A), the reverse sequence one count down. Both
// lines are low at t = 0 (docs/interfaces.md). Returns the count after each edge.
struct Decoded {
  std::vector<long long> t_ns;
  std::vector<int> count;
};
Decoded decode(const std::vector<Edge>& edges) {
  static const int kPhase[2][2] = {{0, 3}, {1, 2}};  // kPhase[A][B]
  int a = 0, b = 0, c = 0;
  Decoded d;
  for (const Edge& e : edges) {
    const int before = kPhase[a][b];
    const int level = (e.code >> 1) & 1;
    if ((e.code & 1) == 0) a = level; else b = level;
    const int step = (kPhase[a][b] - before + 4) % 4;
    if (step == 1) ++c;
    else if (step == 3) --c;
    else ADD_FAILURE() << "edge without a change of phase at t_ns " << e.t_ns;
    d.t_ns.push_back(e.t_ns);
    d.count.push_back(c);
  }
  return d;
}

// A level track without resistance; the powered axles have no brakes, so a reversal at rest
// leaves nothing applied and traction starts both runs from the same state.
nlohmann::json unbraked_frictionless() {
  nlohmann::json in = frictionless_input();
  for (auto& w : in["vehicle"]["wheelsets"]) w["braked"] = false;
  in["train"]["trailing_brake_decel_mps2"] = 0.0;
  return in;
}

// --- Parity ------------------------------------------------------------------------------

// Forward: [hold (met at rest: skipped), traction]; reverse: [reversal (met at rest: the
// handle flips at once), traction]. Both start from the same state (the first phase's
// brake applied); the laws are odd in s, v, omega and the torque, so the reversed run is
// the mirror image: s_B = -s_A, v_B = -v_A, path_B = path_A.
TEST(Parity, TractionFromRestInReverseIsTheMirrorImageOfTractionForward) {
  nlohmann::json a = frictionless_input();
  a["driver"]["initial_speed_mps"] = 0.0;
  a["max_duration_s"] = 60.0;
  nlohmann::json b = a;
  a["driver"]["phases"] = {phase("hold", standstill()), traction(0.7, dur(30.0))};
  b["driver"]["phases"] = {phase("reversal", standstill()), traction(0.7, dur(30.0))};
  const PlantRun ra = run_named(a, "parity_fwd"), rb = run_named(b, "parity_rev");
  ASSERT_EQ(ra.result.exit_code, 0) << ra.result.message;
  ASSERT_EQ(rb.result.exit_code, 0) << rb.result.message;
  ASSERT_EQ(ra.truth.size(), rb.truth.size());
  ASSERT_GT(ra.truth.back().s_m, 100.0);  // the forward run did go forward (about 240 m)
  // The two runs are not bit-identical (below), so they agree to the solver's accuracy: the
  // relative tolerance 1e-9 per step, accumulated over the run's ~3000 steps, bounded here
  // by 3e-9 of the largest value (measured: 1.1e-9 in s, 0.8e-9 in v).
  const double scale = std::fabs(ra.truth.back().s_m), vscale = std::fabs(ra.truth.back().v_mps);
  double worst_s = 0.0, worst_v = 0.0;
  for (std::size_t k = 0; k < ra.truth.size(); ++k) {
    const auto &x = ra.truth[k], &y = rb.truth[k];
    worst_s = std::max(worst_s, std::fabs(y.s_m + x.s_m) / scale);
    worst_v = std::max(worst_v, std::fabs(y.v_mps + x.v_mps) / vscale);
    ASSERT_NEAR(y.s_m, -x.s_m, 3e-9 * scale) << "cycle " << x.cycle;
    ASSERT_NEAR(y.v_mps, -x.v_mps, 3e-9 * vscale) << "cycle " << x.cycle;
    ASSERT_NEAR(y.path_m, x.path_m, 3e-9 * scale) << "cycle " << x.cycle;
    // omega r: within the solver's tolerance on omega (1e-8 rad/s absolute, r = 0.46 m); the
    // difference-quotient Jacobian's increments are not odd in y, so the runs are not bit-identical
    for (int i = 0; i < x.n_wheelsets; ++i)
      ASSERT_NEAR(y.wheel_speed_mps[static_cast<std::size_t>(i)], -x.wheel_speed_mps[static_cast<std::size_t>(i)],
                  1e-7);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %.3g", worst_s, worst_v);
  RecordProperty("worst_relative_s_v", buf);
  // The tachometers mirror too: the same number of edges, counting down instead of up.
  for (int tacho = 0; tacho < 2; ++tacho) {
    const Decoded da = decode(edges_of(ra, tacho)), db = decode(edges_of(rb, tacho));
    ASSERT_FALSE(da.count.empty());
    EXPECT_EQ(db.count.back(), -da.count.back()) << "tacho " << tacho;
    EXPECT_LT(*std::max_element(db.count.begin(), db.count.end()), 0) << "tacho " << tacho;  // never up
  }
}

// --- Closed form of constant-effort traction ------------------------------------------------

// Without resistance or brakes, on a level track, in full adhesion: the motor torque follows
// its first-order lag, T(t) = e T_max (1 - exp(-t/tau)), so (rotating masses in m_eq, creep
// neglected)
//   v(t) = d a (t - tau (1 - exp(-t/tau))),  s(t) = d a (t^2/2 - tau t + tau^2 (1 - exp(-t/tau))),
//   a = n_p e T_max / (r m_eq), d = +1 forward, -1 reverse; path(t) = |s(t)|.
TEST(ConstantEffortTraction, FromRestInEitherDirectionFollowsTheClosedFormOfTheTorqueLag) {
  const double effort = 0.5;
  for (const double d : {1.0, -1.0}) {
    nlohmann::json in = unbraked_frictionless();
    in["driver"]["initial_speed_mps"] = 0.0;
    in["max_duration_s"] = 30.0;
    if (d > 0.0) in["driver"]["phases"] = {traction(effort, dur(20.0))};
    else in["driver"]["phases"] = {phase("reversal", standstill()), traction(effort, dur(20.0))};
    const PlantRun r = run_named(in, d > 0.0 ? "closed_form_fwd" : "closed_form_rev");
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    const auto& tr = in["vehicle"]["traction"];
    int n_powered = 0;
    for (const auto& w : in["vehicle"]["wheelsets"]) n_powered += w["powered"].get<bool>() ? 1 : 0;
    const double tau = tr["torque_time_constant_s"].get<double>();
    const double a = n_powered * effort * tr["max_torque_per_axle_Nm"].get<double>() / (kR * equivalent_mass_kg(in));
    // torque-limited throughout: omega T_max < P_max
    ASSERT_LT(r.truth.back().wheel_speed_mps[0] / kR * tr["max_torque_per_axle_Nm"].get<double>(),
              tr["max_power_per_axle_W"].get<double>());
    for (std::size_t k = 99; k < r.truth.size(); k += 100) {  // every second from 1 s
      const double t = t_of(r.truth[k]), e = 1.0 - std::exp(-t / tau);
      const double v = d * a * (t - tau * e), s = d * a * (0.5 * t * t - tau * t + tau * tau * e);
      EXPECT_NEAR(r.truth[k].v_mps, v, 2e-3 * std::fabs(v)) << "d = " << d << ", t = " << t;
      EXPECT_NEAR(r.truth[k].s_m, s, 2e-3 * std::fabs(s)) << "d = " << d << ", t = " << t;
      EXPECT_NEAR(r.truth[k].path_m, std::fabs(s), 2e-3 * std::fabs(s)) << "d = " << d << ", t = " << t;
    }
  }
}

// --- A run forward, stop, reversal, back -----------------------------------------------------

struct ForwardStopBack {
  nlohmann::json in;
  PlantRun r;
  ForwardStopBack() {
    in = nominal_input();  // Davis resistance, trailing train, brakes, WSP and anti-slip on
    in["track"]["length_m"] = 5000.0;
    in["driver"]["initial_speed_mps"] = 0.0;
    in["driver"]["initial_position_m"] = 2000.0;
    in["max_duration_s"] = 300.0;
    in["driver"]["phases"] = {traction(1.0, {{"speed_mps", 10.0}}), brake(1.0, standstill()),
                              phase("reversal", dur(3.0)), traction(1.0, {{"speed_mps", 8.0}}),
                              phase("coast", dur(2.0))};
    r = run_named(in, "forward_stop_back");
  }
};

// The speed is positive, then exactly 0 at rest (latched) for at least the reversal's 3 s, then
// negative: one change of sign, and only through a standstill.
TEST(Reversal, TruthSpeedChangesSignExactlyOnceAndOnlyThroughAStandstill) {
  const ForwardStopBack f;
  ASSERT_EQ(f.r.result.exit_code, 0) << f.r.result.message;
  const auto& tr = f.r.truth;
  int changes = 0, last_sign = 0;
  for (const auto& t : tr) {
    const int sg = t.v_mps > 0.0 ? 1 : (t.v_mps < 0.0 ? -1 : 0);
    if (sg != 0 && last_sign != 0 && sg != last_sign) ++changes;
    if (sg != 0) last_sign = sg;
  }
  EXPECT_EQ(changes, 1);
  EXPECT_EQ(last_sign, -1);
  // Between the last sample going forward and the first going back: only exact zeros (the
  // standstill latch), for at least the reversal's 3 s.
  std::size_t k_neg = 0;
  while (k_neg < tr.size() && !(tr[k_neg].v_mps < 0.0)) ++k_neg;
  ASSERT_LT(k_neg, tr.size());
  std::size_t k_pos = k_neg;
  while (k_pos > 0 && !(tr[k_pos].v_mps > 0.0)) --k_pos;
  ASSERT_GT(tr[k_pos].v_mps, 0.0);
  for (std::size_t k = k_pos + 1; k < k_neg; ++k) ASSERT_EQ(tr[k].v_mps, 0.0) << "cycle " << tr[k].cycle;
  EXPECT_GE(t_of(tr[k_neg - 1]) - t_of(tr[k_pos + 1]), 3.0 - 0.011);
  // until.speed_mps in reverse compares |v|: the reverse traction ended on crossing -8 m/s (the
  // first sample past it, a cycle later at most: 10 ms at < 0.5 m/s^2).
  double v_past = 0.0;
  for (const auto& t : tr)
    if (t.v_mps <= -8.0) { v_past = t.v_mps; break; }
  EXPECT_NEAR(v_past, -8.0, 0.01);
}

// Path and signed position: p = s while going forward; after the stop at s_stop,
// p = s_stop + (s_stop - s). The truth's s is the displacement from initial_position_m.
TEST(Reversal, PathLengthIsForwardRunPlusDistanceBackAndPositionIsSignedDisplacement) {
  const ForwardStopBack f;
  ASSERT_EQ(f.r.result.exit_code, 0) << f.r.result.message;
  double s_stop = 0.0;
  for (const auto& t : f.r.truth) s_stop = std::max(s_stop, t.s_m);
  ASSERT_GT(s_stop, 50.0);
  EXPECT_NEAR(f.r.truth.front().s_m, 0.0, 1.0);  // displacement, not the track position 2000 m
  bool back = false;
  for (const auto& t : f.r.truth) {
    back = back || t.v_mps < 0.0;
    const double p = back ? 2.0 * s_stop - t.s_m : t.s_m;
    ASSERT_NEAR(t.path_m, p, 1e-5) << "cycle " << t.cycle;
  }
  EXPECT_LT(f.r.truth.back().s_m, s_stop - 20.0);
}

// Tachometer edges decoded in quadrature count up going forward and down going back; the
// counts agree with the wheel's travel, 4N counts per revolution of 2 pi r (creep < 1 %).
TEST(Reversal, TachometerEdgesCountDownWhenReversing) {
  const ForwardStopBack f;
  ASSERT_EQ(f.r.result.exit_code, 0) << f.r.result.message;
  const double counts_per_m = 4.0 * 200.0 / (2.0 * M_PI * kR);
  double s_stop = 0.0;
  long long t_stop_ns = 0;
  for (const auto& t : f.r.truth)
    if (t.s_m > s_stop) { s_stop = t.s_m; t_stop_ns = t.t_ns; }
  const double s_end = f.r.truth.back().s_m;
  for (int tacho = 0; tacho < 2; ++tacho) {
    const Decoded d = decode(edges_of(f.r, tacho));
    ASSERT_FALSE(d.count.empty());
    int peak = 0, ups_after = 0, downs_before = 0;
    for (std::size_t k = 0; k < d.count.size(); ++k) {
      const int step = d.count[k] - (k > 0 ? d.count[k - 1] : 0);
      if (d.t_ns[k] <= t_stop_ns && step < 0) ++downs_before;
      if (d.t_ns[k] > t_stop_ns && step > 0) ++ups_after;
      peak = std::max(peak, d.count[k]);
    }
    EXPECT_EQ(downs_before, 0) << "tacho " << tacho;
    EXPECT_EQ(ups_after, 0) << "tacho " << tacho;
    EXPECT_NEAR(peak, counts_per_m * s_stop, 0.01 * counts_per_m * s_stop + 2) << "tacho " << tacho;
    EXPECT_NEAR(d.count.back(), counts_per_m * s_end, 0.01 * counts_per_m * s_stop + 2) << "tacho " << tacho;
  }
}

// --- Braking before the handle flips, and braking in reverse ---------------------------------

// A reversal that starts at 20 m/s brakes at full service first: constant deceleration
// a = sum T_b(p_service)/r / m_eq (no resistance, constant pad friction, full adhesion),
// stop after v0^2 / (2a); then the handle flips and the brake is held its 2 s; traction then
// goes towards B.
TEST(ReversalWhileMoving, ServiceBrakesToRestAtTheClosedFormRateBeforeTheHandleFlips) {
  nlohmann::json in = frictionless_input();
  const double v0 = 20.0;
  in["driver"]["initial_speed_mps"] = v0;
  in["max_duration_s"] = 120.0;
  in["driver"]["phases"] = {phase("reversal", dur(2.0)), traction(0.5, dur(10.0))};
  const PlantRun r = run_named(in, "reversal_while_moving");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double decel = 4.0 * brake_torque_Nm(in, in["vehicle"]["brake"]["service_pressure_Pa"].get<double>()) / kR /
                       equivalent_mass_kg(in);
  std::size_t k_stop = 0;
  while (k_stop < r.truth.size() && r.truth[k_stop].v_mps > 0.0) ++k_stop;
  ASSERT_LT(k_stop, r.truth.size());
  for (std::size_t k = 50; k < k_stop && r.truth[k].v_mps > 1.0; k += 20)  // after the creep transient
    EXPECT_NEAR(r.truth[k].a_mps2, -decel, 0.01 * decel) << "t = " << t_of(r.truth[k]);
  EXPECT_NEAR(r.truth[k_stop].s_m, v0 * v0 / (2.0 * decel), 0.01 * v0 * v0 / (2.0 * decel));
  EXPECT_NEAR(t_of(r.truth[k_stop]), v0 / decel, 0.01 * v0 / decel);
  std::size_t k_move = k_stop;
  while (k_move < r.truth.size() && r.truth[k_move].v_mps == 0.0) ++k_move;
  ASSERT_LT(k_move, r.truth.size());
  EXPECT_GE(t_of(r.truth[k_move]) - t_of(r.truth[k_stop]), 2.0);  // held for the phase's 2 s
  for (std::size_t k = k_move; k < r.truth.size(); ++k) ASSERT_LT(r.truth[k].v_mps, 0.0) << "t = " << t_of(r.truth[k]);
  EXPECT_LT(r.truth.back().s_m, r.truth[k_stop].s_m - 5.0);
}

// Braking while going towards B: the deceleration is the brake force of the cylinder
// pressures at each instant, a = +sum T_b(p_c,i)/r / m_eq (positive: against the motion).
TEST(BrakingInReverse, DeceleratesAtTheBrakeForceOfTheCylinderPressures) {
  nlohmann::json in = frictionless_input();
  in["driver"]["initial_speed_mps"] = 0.0;
  in["max_duration_s"] = 120.0;
  in["driver"]["phases"] = {phase("reversal", standstill()), traction(1.0, {{"speed_mps", 15.0}}),
                            brake(0.5, standstill()), phase("hold", dur(1.0))};
  const PlantRun r = run_named(in, "braking_in_reverse");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  const double m_eq = equivalent_mass_kg(in);
  int checked = 0;
  double v_end_traction = 0.0;  // first sample at or past -15 m/s: until.speed_mps compares |v|
  for (const auto& t : r.truth) {
    if (v_end_traction == 0.0 && t.v_mps <= -15.0) v_end_traction = t.v_mps;
    // after the motor torque has decayed (its lag) and while the brake acts
    if (!(t.v_mps < -1.0) || t.brake_demand != 0.5 || std::fabs(t.traction_torque_nm[0]) > 1.0) continue;
    double f = 0.0;
    for (double p : t.brake_cylinder_pressure_pa) f += brake_torque_Nm(in, p) / kR;
    if (f < 1e4) continue;  // the brake still filling
    EXPECT_NEAR(t.a_mps2, f / m_eq, 0.01 * f / m_eq) << "t = " << t_of(t);
    ++checked;
  }
  EXPECT_NEAR(v_end_traction, -15.0, 0.02);
  EXPECT_GT(checked, 100);
  EXPECT_EQ(r.truth.back().v_mps, 0.0);
}

// --- Wheel slide protection and anti-slip towards B ------------------------------------------

// The WSP reads the axle speeds in the direction of travel: braking at mu = 0.05 going back,
// it keeps every wheel turning (no lock above 3 m/s); without it the wheels lock.
TEST(WspInReverse, KeepsTheWheelsFromLockingOnLowAdhesion) {
  for (const bool wsp : {true, false}) {
    nlohmann::json in = nominal_input();
    in["switches"]["wsp"] = wsp;
    in["switches"]["anti_slip"] = true;
    in["driver"]["initial_speed_mps"] = 0.0;
    in["driver"]["initial_position_m"] = 1500.0;
    in["max_duration_s"] = 300.0;
    in["track"]["adhesion"] = {{{"from_m", 0.0}, {"mu", 0.05}}, {{"from_m", 1200.0}, {"mu", 0.3}}};
    in["driver"]["phases"] = {phase("reversal", standstill()), traction(1.0, {{"distance_m", 1190.0}}),
                              brake(1.0, dur(6.0))};
    const PlantRun r = run_named(in, wsp ? "wsp_reverse_on" : "wsp_reverse_off");
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    double worst = 1e9;  // smallest |omega r| / |v| while braking above 3 m/s
    int vented = 0;
    for (const auto& t : r.truth) {
      if (t.brake_demand != 1.0 || !(t.v_mps < -3.0)) continue;
      for (int i = 0; i < t.n_wheelsets; ++i) {
        worst = std::min(worst, -t.wheel_speed_mps[static_cast<std::size_t>(i)] / -t.v_mps);
        vented += t.wsp_state[static_cast<std::size_t>(i)] == 2 ? 1 : 0;
      }
    }
    ASSERT_LT(r.truth.back().v_mps, -3.0);  // still going back at the end: braking throughout
    if (wsp) {
      EXPECT_GT(worst, 0.3);
      EXPECT_GT(vented, 0);
    } else {
      EXPECT_LT(worst, 0.05);
    }
  }
}

// The anti-slip reads the axle speeds in the direction of travel: full traction towards B at
// mu = 0.08 keeps the wheel slip |omega r - v| small; without it the wheels spin up.
TEST(AntiSlipInReverse, LimitsTheWheelSpinOnLowAdhesion) {
  for (const bool as : {true, false}) {
    nlohmann::json in = nominal_input();
    in["switches"]["anti_slip"] = as;
    in["driver"]["initial_speed_mps"] = 0.0;
    in["driver"]["initial_position_m"] = 1500.0;
    in["max_duration_s"] = 60.0;
    in["track"]["adhesion"] = {{{"from_m", 0.0}, {"mu", 0.08}}};
    in["driver"]["phases"] = {phase("reversal", standstill()), traction(1.0, dur(15.0))};
    const PlantRun r = run_named(in, as ? "anti_slip_reverse_on" : "anti_slip_reverse_off");
    ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
    double slip = 0.0;  // largest |omega r - v| in the last 10 s
    for (const auto& t : r.truth) {
      if (t_of(t) < 5.0) continue;
      for (int i = 0; i < t.n_wheelsets; ++i)
        slip = std::max(slip, std::fabs(t.wheel_speed_mps[static_cast<std::size_t>(i)] - t.v_mps));
    }
    ASSERT_LT(r.truth.back().v_mps, -0.25);  // the train does go back (0.67 m/s with, 0.30 without)
    if (as) EXPECT_LT(slip, 2.0);
    else EXPECT_GT(slip, 5.0);
  }
}

// --- The full 3D model -----------------------------------------------------------------------

// Forward to 5 m/s, stop, reversal, back to 5 m/s, stop, on the full 3D model from track
// position 1000 m: one change of sign through a standstill, p = s_stop + (s_stop - s) after
// the stop, |v| = 5 m/s reached going back, the wheelsets stay centred within the flange
// clearance going back, and the tachometers count down.
TEST(Plant3dReversal, ForwardStopReverseRunsBackWithTheSameLawsOfPathAndSign) {
  nlohmann::json in = nominal_input();
  in["vehicle"]["model"] = "full3d";
  in["track"]["length_m"] = 3000.0;
  in["driver"]["initial_speed_mps"] = 0.0;
  in["driver"]["initial_position_m"] = 1000.0;
  in["max_duration_s"] = 200.0;
  in["driver"]["phases"] = {traction(1.0, {{"speed_mps", 5.0}}), brake(1.0, standstill()),
                            phase("reversal", dur(2.0)), traction(1.0, {{"speed_mps", 5.0}}),
                            brake(1.0, standstill())};
  const PlantRun r = run_named(in, "full3d_reversal");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.message;
  int changes = 0, last = 0;
  double s_stop = 0.0, v_min = 0.0, lateral = 0.0;
  for (const auto& t : r.truth) {
    const int sg = t.v_mps > 0.0 ? 1 : (t.v_mps < 0.0 ? -1 : 0);
    if (sg != 0 && last != 0 && sg != last) ++changes;
    if (sg != 0) last = sg;
    s_stop = std::max(s_stop, t.s_m);
    v_min = std::min(v_min, t.v_mps);
    for (double y : t.wheelset_lateral_m) lateral = std::max(lateral, std::fabs(y));
  }
  EXPECT_EQ(changes, 1);
  EXPECT_NEAR(v_min, -5.0, 0.05);
  EXPECT_LT(lateral, 0.008);
  ASSERT_GT(s_stop, 5.0);
  bool back = false;
  for (const auto& t : r.truth) {
    back = back || t.v_mps < 0.0;
    ASSERT_NEAR(t.path_m, back ? 2.0 * s_stop - t.s_m : t.s_m, 1e-4) << "cycle " << t.cycle;
  }
  const double counts_per_m = 4.0 * 200.0 / (2.0 * M_PI * kR);
  for (int tacho = 0; tacho < 2; ++tacho) {
    const Decoded d = decode(edges_of(r, tacho));
    ASSERT_FALSE(d.count.empty());
    EXPECT_NEAR(d.count.back(), counts_per_m * r.truth.back().s_m, 0.02 * counts_per_m * s_stop + 2);
  }
}

// --- Input --------------------------------------------------------------------------------

TEST(ReversalInput, ASpeedOrPositionConditionAndAPositionOffTheTrackAreRejected) {
  nlohmann::json in = nominal_input();
  in["driver"]["phases"] = {phase("reversal", {{"speed_mps", 1.0}})};
  EXPECT_THROW(parse_plant_input_text(in.dump(), "x.json"), std::exception);
  in["driver"]["phases"] = {phase("reversal", {{"distance_m", 1.0}})};
  EXPECT_THROW(parse_plant_input_text(in.dump(), "x.json"), std::exception);
  in["driver"]["phases"] = {phase("reversal", dur(1.0))};
  EXPECT_NO_THROW(parse_plant_input_text(in.dump(), "x.json"));
  in["driver"]["initial_position_m"] = in["track"]["length_m"].get<double>() + 1.0;
  EXPECT_THROW(parse_plant_input_text(in.dump(), "x.json"), std::exception);
  in["driver"]["initial_position_m"] = -1.0;
  EXPECT_THROW(parse_plant_input_text(in.dump(), "x.json"), std::exception);
}

}  // namespace
}  // namespace odosil::plant::test
