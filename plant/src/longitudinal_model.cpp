#include "odosil/plant/vehicle/longitudinal_model.hpp"

#include <algorithm>
#include <cmath>

#include "odosil/plant/contact/adhesion_energy.hpp"

namespace odosil::plant {
namespace {
constexpr int kMaxWheelsets = 64;
}  // namespace

LongitudinalModel::LongitudinalModel(const VehicleParams& vehicle, const TrainParams& train,
                                     const Track& track)
    : DrivetrainVehicleModel(vehicle, train, DrivetrainLayout{kGlobalStates + kPhi, kStatesPerWheelset},
                             vehicle.wheelsets.size()),
      track_(track),
      contact_(vehicle.contact),
      n_(static_cast<int>(vehicle.wheelsets.size())) {}

void LongitudinalModel::initial_state(double v0_mps, const DriverCommand& cmd, double* y) const {
  y[0] = 0.0;
  y[1] = 0.0;
  y[2] = v0_mps;
  drive_.initial_state(cmd, y);
  for (int i = 0; i < n_; ++i) {
    y[index(i, kPhi)] = 0.0;
    y[index(i, kOmega)] = v0_mps / drive_.radius_m(i);
  }
}

void LongitudinalModel::wheelset_forces(const double* y, double* creep_force_N, double* creepage,
                                        double* mu, double* brake_Nm) const {
  const double v = y[2];
  const AdhesionZone& zone = track_.adhesion(y[0]);
  const double mu0 = zone.model == AdhesionModel::kEnergy ? zone.mu_d : zone.mu;
  const double v_den = std::max(std::fabs(v), contact_.params().v_reg_mps);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double r = drive_.radius_m(i);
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
        f = energy_creep_force(contact_, creepage[k], slip_mps, drive_.axle_load_N(), zone.mu_d, zone.mu_r).force;
      else
        f = contact_.evaluate(creepage[k], slip_mps, drive_.axle_load_N(), zone.mu);
      creep_force_N[k] = f.force_N;
      mu[k] = f.mu;
    }
    brake_Nm[k] = drive_.applied_brake_torque_Nm(y[index(i, kCylinder)], omega * r, latched_);
  }
}

void LongitudinalModel::derivatives(double /*t_s*/, const double* y, const DriverCommand& cmd,
                                    double* ydot) const {
  double F[kMaxWheelsets], s[kMaxWheelsets], mu[kMaxWheelsets], Tb[kMaxWheelsets];
  drive_.pneumatic_rates(y, cmd, inputs_, ydot);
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
    ydot[index(i, kOmega)] = drive_.axle_acceleration_rps2(y, i, inputs_, Tb[k], F[k] * drive_.radius_m(i));
  }
  const double trailing_brake_N = drive_.trailing_brake_N(y[3], v);
  const double m_total_kg = drive_.total_mass_kg();
  const double force_N = sum_F - drive_.vehicle_resistance_N(v) - drive_.trailing_resistance_N(v) -
                         trailing_brake_N - m_total_kg * kGravity_mps2 * std::sin(theta);
  ydot[0] = v;
  ydot[1] = std::fabs(v);
  ydot[2] = force_N / m_total_kg;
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
    out.wheel_speed_mps[k] = y[index(i, kOmega)] * drive_.radius_m(i);
    out.traction_torque_Nm[k] = drive_.motor_torque_Nm(y, i, inputs_);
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
  const double gravity_N = -drive_.total_mass_kg() * kGravity_mps2 * std::sin(track_.gradient_rad(y[0]));
  return drive_.hold_margin_N(y, inputs_, track_.mu0(y[0]), gravity_N);
}

void LongitudinalModel::latch(double* y) {
  latched_ = true;
  y[2] = 0.0;
  for (int i = 0; i < n_; ++i) y[index(i, kOmega)] = 0.0;
}

double LongitudinalModel::resistance_N(double s_m, double v_mps) const {
  return drive_.resistance_N(v_mps, track_.gradient_rad(s_m));
}

}  // namespace odosil::plant
