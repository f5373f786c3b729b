// Longitudinal rail-vehicle model: one rigid train (the simulated vehicle plus the lumped
// trailing train) on a track with gradients, n wheelsets with their own rotation, Polach or
// energy-based creep forces, a pneumatic brake with per-axle EVR/EVS valves and per-axle
// traction drives with a torque lag.
//
// State y (size 5 + 6n):
//   y[0] = s        along-track position of the reference point [m]
//   y[1] = p        absolute path length [m]                         dp/dt = |v|
//   y[2] = v        train speed [m/s]
//   y[3] = b_tr     trailing-train brake demand after its lag [-]      db/dt = (d - b)/tau_d
//   y[4] = p_d      distributor pressure [Pa]     dp_d/dt = (p_t - p_d)/tau_fill (p_t > p_d) or /tau_empty
//   per wheelset i, base k = 5 + 6i:
//   y[k+0] = phi_i   rotation angle [rad]                             dphi/dt = omega_i
//   y[k+1] = omega_i angular speed [rad/s]
//   y[k+2] = p_c,i   brake cylinder pressure [Pa]  dp_c/dt = x_R (p_d - p_c)/tau_cf - x_S p_c/tau_cv
//   y[k+3] = x_R,i   EVR opening [0..1]            dx_R/dt = (u_R - x_R)/tau_EVR, u_R = 1 in fill
//   y[k+4] = x_S,i   EVS opening [0..1]            dx_S/dt = (u_S - x_S)/tau_EVS, u_S = 1 in vent
//   y[k+5] = T_d,i   driver's torque demand at the axle [N m]  dT_d/dt = (T_cmd - T_d)/tau_t
//                    (the traction controller's ramp of the driver's effort)
//
// The pneumatic brake, pad friction, traction drive with its torque lag and anti-slip factor,
// Davis resistances and the trailing brake are the Drivetrain's (drivetrain.hpp has their
// equations); this model owns one, laid out at y[5 + 6i ...].
// Equations of motion (free mode):
//   (m_v + m_tr) dv/dt = sum_i F_i - R_v(v) - R_tr(v) - b_tr*a_tr*m_tr*sat(v/v_c)
//                        - (m_v + m_tr) g sin(theta(s))
//   J_eq,i domega_i/dt = T_t,i - T_b,i*sat(omega_i r_i / v_c) - F_i r_i,
//   J_eq,i = J_wheelset,i + J_motor i^2 on powered axles.
//   F_i  Polach(s_i, w_i, Q, mu0(s)) or the energy model (adhesion_energy.hpp) by track zone
//   s_i = (omega_i r_i - v)/max(|v|, v_reg), w_i = |omega_i r_i - v|, Q = m_v g / n
// sat(x) = clamp(x, -1, 1) is the regularised sign of the Coulomb-type terms, v_c = 1e-3 m/s.
// At rest those terms are static forces, so a held vehicle is latched: ds/dt = dp/dt = dv/dt =
// dphi/dt = domega/dt = 0 exactly and only the pneumatic and torque lags evolve.
//
// The valve commands u and the anti-slip factors k_as are set between solver segments by
// the discrete controllers (wsp.hpp) through set_valve_command / set_torque_factor.
#pragma once

#include <vector>

#include "odosil/plant/contact/contact_polach.hpp"
#include "odosil/plant/core/vehicle_model.hpp"
#include "odosil/plant/track/track.hpp"
#include "odosil/plant/vehicle/drivetrain.hpp"
#include "odosil/plant/vehicle/drivetrain_vehicle_model.hpp"
#include "odosil/plant/vehicle/vehicle_params.hpp"

namespace odosil::plant {

class LongitudinalModel final : public DrivetrainVehicleModel {
 public:
  static constexpr int kGlobalStates = 5;
  static constexpr int kStatesPerWheelset = 6;
  enum WheelsetState { kPhi = 0, kOmega = 1, kCylinder = 2, kEvr = 3, kEvs = 4, kTorque = 5 };
  static_assert(Drivetrain::is_axle_block(kPhi, kOmega, kCylinder, kEvr, kEvs, kTorque), "drivetrain.hpp");

  LongitudinalModel(const VehicleParams& vehicle, const TrainParams& train, const Track& track);

  int state_size() const override { return kGlobalStates + kStatesPerWheelset * n_; }
  int num_wheelsets() const override { return n_; }
  static int index(int wheelset, WheelsetState s) { return kGlobalStates + kStatesPerWheelset * wheelset + s; }
  int wheel_angle_index(int i) const override { return index(i, kPhi); }
  double wheel_speed_mps(const double* y, int i) const override { return y[index(i, kOmega)] * wheel_radius_m(i); }

  void initial_state(double v0_mps, const DriverCommand& cmd, double* y) const override;
  void derivatives(double t_s, const double* y, const DriverCommand& cmd,
                   double* ydot) const override;
  void outputs(double t_s, const double* y, const DriverCommand& cmd,
               ModelOutputs& out) const override;
  std::vector<double> abs_tolerances() const override;
  double position_m(const double* y) const override { return y[0]; }
  double speed_mps(const double* y) const override { return y[2]; }

  double hold_margin_N(const double* y, const DriverCommand& cmd) const override;
  void latch(double* y) override;

  double resistance_N(double s_m, double v_mps) const override;

  double axle_load_N() const { return drive_.axle_load_N(); }

 private:
  // Per-wheelset forces at a state; fills the arrays of size n_.
  void wheelset_forces(const double* y, double* creep_force_N, double* creepage, double* mu,
                       double* brake_Nm) const;

  // Constant (from the scenario); the drivetrain, its inputs and the latch are
  // DrivetrainVehicleModel's:
  const Track& track_;
  const PolachContact contact_;
  const int n_;
};

}  // namespace odosil::plant
