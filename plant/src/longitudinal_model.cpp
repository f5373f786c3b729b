#include "odosil/plant/longitudinal_model.hpp"

#include <algorithm>
#include <cmath>

#include "odosil/plant/adhesion_energy.hpp"

namespace odosil::plant {
namespace {
constexpr int kMaxWheelsets = 64;
inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }
inline double davis_N(const DavisParams& d, double v_mps, double v_c) {
  return d.a_N * sat(v_mps / v_c) + d.b_N_per_mps * v_mps + d.c_N_per_mps2 * v_mps * std::fabs(v_mps);
}
/// First-order lag towards `target` with separate rising and falling time constants.
inline double lag(double target, double x, double tau_rise, double tau_fall) {
  return (target - x) / (target > x ? tau_rise : tau_fall);
}
}  // namespace

LongitudinalModel::LongitudinalModel(const VehicleParams& vehicle, const TrainParams& train,
                                     const Track& track)
    : veh_(vehicle),
      train_(train),
      track_(track),
      contact_(vehicle.contact),
      n_(static_cast<int>(vehicle.wheelsets.size())) {
  const double j_drive = veh_.traction.motor_inertia_kgm2 * veh_.traction.gear_ratio * veh_.traction.gear_ratio;
  for (const auto& w : veh_.wheelsets) {
    radius_m_.push_back(0.5 * w.wheel_diameter_m);
    inertia_kgm2_.push_back(w.inertia_kgm2 + (w.powered ? j_drive : 0.0));
  }
  valve_.assign(static_cast<std::size_t>(n_), ValveCommand::kFill);
  torque_factor_.assign(static_cast<std::size_t>(n_), 1.0);
  m_total_kg_ = veh_.mass_kg + train_.trailing_mass_kg;
  axle_load_N_ = veh_.mass_kg * kGravity_mps2 / n_;
}

double LongitudinalModel::traction_torque_Nm(double effort, double omega_rps) const {
  if (effort <= 0.0) return 0.0;
  const double w = std::fabs(omega_rps);
  double t = veh_.traction.max_torque_per_axle_Nm;
  if (w * t > veh_.traction.max_power_per_axle_W) t = veh_.traction.max_power_per_axle_W / w;
  return effort * t;
}

double LongitudinalModel::target_pressure_Pa(const DriverCommand& cmd) const {
  return cmd.emergency ? veh_.brake.emergency_pressure_Pa : cmd.brake_demand * veh_.brake.service_pressure_Pa;
}

double LongitudinalModel::pad_mu(double u_mps) const {
  const BrakeParams& b = veh_.brake;
  const double u = std::fabs(u_mps);
  return b.pad_mu * (1.0 + b.pad_mu_speed_a_s_per_m * u) / (1.0 + b.pad_mu_speed_b_s_per_m * u);
}

double LongitudinalModel::brake_torque_Nm(double p_Pa, double u_mps) const {
  const BrakeParams& b = veh_.brake;
  return pad_mu(u_mps) * b.clamp_force_per_pressure_N_per_Pa * std::max(p_Pa, 0.0) * b.friction_radius_m;
}

void LongitudinalModel::initial_state(double v0_mps, const DriverCommand& cmd, double* y) const {
  const double p_t = target_pressure_Pa(cmd);
  y[0] = 0.0;
  y[1] = 0.0;
  y[2] = v0_mps;
  y[3] = cmd.emergency ? 1.0 : cmd.brake_demand;
  y[4] = p_t;
  for (int i = 0; i < n_; ++i) {
    const auto& w = veh_.wheelsets[static_cast<std::size_t>(i)];
    const double omega = v0_mps / radius_m_[static_cast<std::size_t>(i)];
    y[index(i, kPhi)] = 0.0;
    y[index(i, kOmega)] = omega;
    y[index(i, kCylinder)] = w.braked ? p_t : 0.0;
    y[index(i, kEvr)] = w.braked ? 1.0 : 0.0;
    y[index(i, kEvs)] = 0.0;
    y[index(i, kTorque)] = 0.0;  // from zero through its lag, as in the 3D model (initial_state there)
  }
}

void LongitudinalModel::wheelset_forces(const double* y, double* creep_force_N, double* creepage,
                                        double* mu, double* brake_Nm) const {
  const double v = y[2];
  const AdhesionZone& zone = track_.adhesion(y[0]);
  const double mu0 = zone.model == AdhesionModel::kEnergy ? zone.mu_d : zone.mu;
  const double v_den = std::max(std::fabs(v), veh_.contact.v_reg_mps);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double r = radius_m_[k];
    const double omega = y[index(i, kOmega)];
    const double slip_mps = omega * r - v;
    if (latched_) {
      creepage[k] = 0.0;
      creep_force_N[k] = 0.0;
      mu[k] = mu0;
    } else {
      creepage[k] = slip_mps / v_den;
      CreepForce f;
      if (zone.model == AdhesionModel::kEnergy)
        f = energy_creep_force(contact_, creepage[k], slip_mps, axle_load_N_, zone.mu_d, zone.mu_r).force;
      else
        f = contact_.evaluate(creepage[k], slip_mps, axle_load_N_, zone.mu);
      creep_force_N[k] = f.force_N;
      mu[k] = f.mu;
    }
    const double tb = brake_torque_Nm(y[index(i, kCylinder)], omega * r);
    brake_Nm[k] = latched_ ? tb : tb * sat(omega * r / kCoulombSpeed_mps);
  }
}

void LongitudinalModel::derivatives(double /*t_s*/, const double* y, const DriverCommand& cmd,
                                    double* ydot) const {
  double F[kMaxWheelsets], s[kMaxWheelsets], mu[kMaxWheelsets], Tb[kMaxWheelsets];
  const BrakeParams& b = veh_.brake;
  const double p_t = target_pressure_Pa(cmd);
  const double d_tr = cmd.emergency ? 1.0 : cmd.brake_demand;
  ydot[3] = lag(d_tr, y[3], b.distributor_fill_time_constant_s, b.distributor_empty_time_constant_s);
  ydot[4] = lag(p_t, y[4], b.distributor_fill_time_constant_s, b.distributor_empty_time_constant_s);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const auto& w = veh_.wheelsets[k];
    const ValveCommand u = w.braked ? valve_[k] : ValveCommand::kHold;
    const double u_r = u == ValveCommand::kFill ? 1.0 : 0.0;
    const double u_s = u == ValveCommand::kVent ? 1.0 : 0.0;
    const double x_r = y[index(i, kEvr)], x_s = y[index(i, kEvs)], p_c = y[index(i, kCylinder)];
    ydot[index(i, kEvr)] = (u_r - x_r) / b.evr_time_constant_s;
    ydot[index(i, kEvs)] = (u_s - x_s) / b.evs_time_constant_s;
    ydot[index(i, kCylinder)] =
        x_r * (y[4] - p_c) / b.cylinder_fill_time_constant_s - x_s * p_c / b.cylinder_vent_time_constant_s;
    // signed: the direction handle (DriverCommand::direction) sets the sense of the torque
    const double t_cmd =
        w.powered ? cmd.direction * traction_torque_Nm(cmd.traction_effort, y[index(i, kOmega)]) : 0.0;
    ydot[index(i, kTorque)] = (t_cmd - y[index(i, kTorque)]) / veh_.traction.torque_time_constant_s;
  }
  if (latched_) {
    ydot[0] = ydot[1] = ydot[2] = 0.0;
    for (int i = 0; i < n_; ++i) ydot[index(i, kPhi)] = ydot[index(i, kOmega)] = 0.0;
    return;
  }
  wheelset_forces(y, F, s, mu, Tb);
  const double v = y[2];
  const double theta = track_.gradient_rad(y[0]);
  double sum_F = 0.0;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    sum_F += F[k];
    ydot[index(i, kPhi)] = y[index(i, kOmega)];
    ydot[index(i, kOmega)] = (torque_factor_[k] * y[index(i, kTorque)] - Tb[k] - F[k] * radius_m_[k]) / inertia_kgm2_[k];
  }
  const double trailing_brake_N = y[3] * train_.trailing_brake_decel_mps2 *
                                  train_.trailing_mass_kg * sat(v / kCoulombSpeed_mps);
  const double force_N = sum_F - davis_N(veh_.davis, v, kCoulombSpeed_mps) -
                         davis_N(train_.trailing_davis, v, kCoulombSpeed_mps) - trailing_brake_N -
                         m_total_kg_ * kGravity_mps2 * std::sin(theta);
  ydot[0] = v;
  ydot[1] = std::fabs(v);
  ydot[2] = force_N / m_total_kg_;
}

void LongitudinalModel::outputs(double t_s, const double* y, const DriverCommand& cmd,
                                ModelOutputs& out) const {
  double ydot[kGlobalStates + kStatesPerWheelset * kMaxWheelsets];
  derivatives(t_s, y, cmd, ydot);
  double F[kMaxWheelsets], s[kMaxWheelsets], mu[kMaxWheelsets], Tb[kMaxWheelsets];
  wheelset_forces(y, F, s, mu, Tb);
  const double theta = track_.gradient_rad(y[0]);
  out.s_m = y[0];
  out.path_m = y[1];
  out.v_mps = y[2];
  out.a_mps2 = ydot[2];
  out.specific_force_mps2[0] = ydot[2] + kGravity_mps2 * std::sin(theta);
  out.specific_force_mps2[1] = 0.0;
  out.specific_force_mps2[2] = kGravity_mps2 * std::cos(theta);
  out.rate_rps[0] = out.rate_rps[1] = out.rate_rps[2] = 0.0;
  out.attitude_rad[0] = 0.0;
  out.attitude_rad[1] = theta;
  out.attitude_rad[2] = 0.0;
  const std::size_t n = static_cast<std::size_t>(n_);
  out.wheel_speed_mps.resize(n);
  out.creepage.assign(s, s + n);
  out.lateral_m.assign(n, 0.0);
  out.mu.assign(mu, mu + n);
  out.brake_torque_Nm.assign(Tb, Tb + n);
  out.traction_torque_Nm.resize(n);
  out.cylinder_pressure_Pa.resize(n);
  out.distributor_pressure_Pa = y[4];
  for (std::size_t k = 0; k < n; ++k) {
    const int i = static_cast<int>(k);
    out.wheel_speed_mps[k] = y[index(i, kOmega)] * radius_m_[k];
    out.traction_torque_Nm[k] = torque_factor_[k] * y[index(i, kTorque)];
    out.cylinder_pressure_Pa[k] = y[index(i, kCylinder)];
  }
}

std::vector<double> LongitudinalModel::abs_tolerances() const {
  std::vector<double> a(static_cast<std::size_t>(state_size()));
  a[0] = 1e-7;  // s [m]
  a[1] = 1e-7;  // p [m]
  a[2] = 1e-9;  // v [m/s]
  a[3] = 1e-9;  // b_tr [-]
  a[4] = 1e-3;  // p_d [Pa]
  for (int i = 0; i < n_; ++i) {
    a[static_cast<std::size_t>(index(i, kPhi))] = 1e-9;       // [rad]
    a[static_cast<std::size_t>(index(i, kOmega))] = 1e-8;     // [rad/s]
    a[static_cast<std::size_t>(index(i, kCylinder))] = 1e-3;  // [Pa]
    a[static_cast<std::size_t>(index(i, kEvr))] = 1e-9;       // [-]
    a[static_cast<std::size_t>(index(i, kEvs))] = 1e-9;       // [-]
    a[static_cast<std::size_t>(index(i, kTorque))] = 1e-4;    // [N m]
  }
  return a;
}

double LongitudinalModel::hold_margin_N(const double* y, const DriverCommand& /*cmd*/) const {
  const double mu0 = track_.mu0(y[0]);
  double capacity_N = veh_.davis.a_N + train_.trailing_davis.a_N +
                      y[3] * train_.trailing_brake_decel_mps2 * train_.trailing_mass_kg;
  double drive_N = 0.0;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double r = radius_m_[k];
    capacity_N += std::min(brake_torque_Nm(y[index(i, kCylinder)], 0.0) / r, mu0 * axle_load_N_);
    drive_N += torque_factor_[k] * y[index(i, kTorque)] / r;
  }
  const double gravity_N = -m_total_kg_ * kGravity_mps2 * std::sin(track_.gradient_rad(y[0]));
  return capacity_N - std::fabs(drive_N + gravity_N);
}

void LongitudinalModel::latch(double* y) {
  latched_ = true;
  y[2] = 0.0;
  for (int i = 0; i < n_; ++i) y[index(i, kOmega)] = 0.0;
}

double LongitudinalModel::equivalent_mass_kg() const {
  double m = m_total_kg_;
  for (std::size_t k = 0; k < radius_m_.size(); ++k) m += inertia_kgm2_[k] / (radius_m_[k] * radius_m_[k]);
  return m;
}

double LongitudinalModel::resistance_N(double s_m, double v_mps) const {
  return davis_N(veh_.davis, v_mps, kCoulombSpeed_mps) +
         davis_N(train_.trailing_davis, v_mps, kCoulombSpeed_mps) +
         m_total_kg_ * kGravity_mps2 * std::sin(track_.gradient_rad(s_m));
}

double LongitudinalModel::traction_force_limit_N(double v_mps) const {
  double f = 0.0;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (veh_.wheelsets[k].powered) f += traction_torque_Nm(1.0, v_mps / radius_m_[k]) / radius_m_[k];
  }
  return f;
}

double LongitudinalModel::brake_force_limit_N() const {
  double f = train_.trailing_brake_decel_mps2 * train_.trailing_mass_kg;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (veh_.wheelsets[k].braked) f += brake_torque_Nm(veh_.brake.service_pressure_Pa, 0.0) / radius_m_[k];
  }
  return f;
}

}  // namespace odosil::plant
