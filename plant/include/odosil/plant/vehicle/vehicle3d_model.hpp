// Full 3D rail-vehicle model (issue #3, plant.md "Vehicle"): one carbody, two bogie frames,
// four wheelsets on a parametric track (track_geometry.hpp), wheel-rail contact from the
// S1002 / UIC60 contact tables (contact_geometry.hpp), Hertz normal problem, Polach
// tangential forces with Kalker's creep coefficients (spin neglected), and the drivetrain
// (drivetrain.hpp: brake, WSP valves, traction drives, Davis; the longitudinal model owns the
// same component, with the same states).
//
// Coordinates (the "moving track frame" method)
//   Every body is described by small displacements relative to the track frame at its own
//   nominal station s_B = s + X_B (carbody X = 0, bogie j X = +-L, wheelset X = X_bogie +-a):
//   x (along track), y (left, in the track plane), z (normal to the track plane, up), roll
//   phi (about x, left side up +), pitch theta (nose up +), yaw psi (about z, to the left +).
//   A body point p = (px, py, pz) [m] from the body centre, seen in the track frame at its
//   own station s_B + px, is displaced by
//     dx = x - pz*theta - py*psi + py*kappa*px
//     dy = y - pz*phi + px*psi - kappa*px^2/2 + pz*phi_t'*px
//     dz = z + py*phi + px*theta - theta_t'*px^2/2 - py*phi_t'*px
//   (kappa curvature, phi_t' cant-angle rate, theta_t' gradient-angle rate at s_B: the
//   versine, the turn of the track frame by kappa*px between the two stations, which makes a
//   stiff bogie's wheelsets take their angles of attack in a curve (issue #19), and the twist).
//   Not included: the analogous -pz*theta_t'*px in dx (vertical curves, small). The time derivatives of
//   the track terms (v*kappa'*px^2/2 ...) are neglected. Forces F at p give the generalised
//   forces Q = J^T F: Q_x = Fx, Q_y = Fy, Q_z = Fz, Q_phi = py Fz - pz Fy,
//   Q_theta = px Fz - pz Fx, Q_psi = px Fy - py Fx.
//
// Equations of motion of a body (mass m, inertias Ix, Iy, Iz) in its track frame
//     m (x'' + v')          = Q_x + m g_x          (bogies; the carbody's x is the reference s)
//     m (y'' + a_y)         = Q_y + m g_y,   a_y = v^2 kappa cos(phi_t)
//     m (z'' + a_z)         = Q_z + m g_z,   a_z = -v^2 kappa sin(phi_t) + v^2 theta_t'
//     Ix (phi'' + v' phi_t')            = Q_phi
//     Iy (theta'' + v' theta_t')        = Q_theta
//     Iz (psi'' + v' kappa + v^2 kappa') = Q_psi
//   gravity in the track frame g_t = (-g sin theta_t, -g sin phi_t cos theta_t,
//   -g cos phi_t cos theta_t). Coriolis terms of the relative motion in the rotating track
//   frame (2 v kappa y' ...) and the wheelset's gyroscopic couple are neglected.
//   Longitudinal: the carbody and the lumped trailing train share the reference speed v,
//     (m_c + m_tr) v' = Q_x,carbody - R_davis(v) - R_tr(v) - B_tr - (m_c + m_tr) g sin theta_t,
//   each bogie with its two wheelsets moves by x_b (traction rod and secondary springs),
//     (m_b + 2 m_w)(x_b'' + v') = Q_x,bogie + sum of the wheelsets' longitudinal creep forces
//                                 - (m_b + 2 m_w) g sin theta_t.
//   The rear-coupler force of the trailing train, -(m_tr (v' + g sin theta) + R_tr + B_tr),
//   acts on the carbody at the coupler height (pitch, load transfer).
//
// Wheelsets: lateral y_w and yaw psi_w are dynamic; vertical z_w and roll phi_w are
//   CONSTRAINED by the contact (rigid contact, no contact springs): z_w(y_w) and
//   phi_w(y_w) from the contact table, and the two normal forces N_L, N_R are the
//   Lagrange multipliers of that constraint, found from the wheelset's quasi-static
//   vertical and roll balance (its vertical and roll inertia forces are neglected):
//     sum_contacts (N n + T) . z + F_prim,z + m_w (g_z - a_z) = 0
//     sum_contacts moment about x + M_prim,x                   = 0
//   solved with the creep forces of the previous iterate (3 fixed iterations).
//   Rotation: J_eq omega' = T_traction - T_brake - (F_x,L r_L + F_x,R r_R).
//   The creep forces and creepages are in the wheelset's axes (yawed by psi_w): in the track
//   frame the wheelset's contact force is (F_x - psi_w F_y,creep, F_y + psi_w F_x), the rails'
//   normal forces not turned (a prismatic rail's normal has no along-track component);
//   -psi_w F_y,creep is the angle of attack's part of the curving resistance (issue #19).
//
// Contact per wheel (tread point of the tread-only table at the wheelset's lateral shift, the
//   rigid constraint; contact_geometry.hpp): contact angle delta, rolling radius r, position.
//   Where the rigid tread point jumps across the profile (the S1002 tread's two-point
//   contact, ~6.1 mm on 1:20), these go over from one point to the other over the lateral
//   shift y_j +- w in which both share the load elastically, w = delta_Q / |tan delta_2 -
//   tan delta_1| with delta_Q the Hertz approach at the static wheel load (smoothstep blend;
//   WheelRailContact::share_tread_jumps, README-3d.md).
//   Flange point (the table's second point, signed gap g along the wheelset normal): elastic
//   Hertz N_f = 4/3 E* sqrt(R_e) d^1.5, d = -g cos(delta_f) > 0, R_e = 1/(2 sqrt(A B)),
//   A = cos(delta_f)/(2 r_f); creepages xi_x,f as below with r_f, e_f; xi_y,f = (psi_w -
//   y_w'/v_den) cos(delta_f); its forces enter the tread normals' vertical and roll balance.
//   Creepages (v_den = max(|v_w|, v_reg)):
//     xi_x,L = (omega r_L - v_w (1 - kappa e_L) + e_L psi_w') / v_den    (e_L = Y of the point, > 0)
//     xi_x,R = (omega r_R - v_w (1 - kappa e_R) + e_R psi_w') / v_den    (e_R < 0)
//     xi_y   = (psi_w - y_w' / v_den) / cos(delta)
//   Hertz (identical steel bodies, E, nu): longitudinal relative curvature A = 1/(2 r),
//   transverse B = (1/R_rail - k_wheel)/2 (k_wheel the S1002 profile's curvature at the
//   point, > 0 concave), clamped B >= 0.2 A; sqrt(a b) = (3 N (1 - nu^2) / (2 E sqrt(A B)))^(1/3)
//   [the circular Hertz contact with the equivalent radius 1/(2 sqrt(A B))], a/b = (B/A)^(2/3)
//   (approximation; verify against Hertz's elliptic-integral table).
//   Polach (Wear 258, 2005): C = 3/8 G/a sqrt((c11 xi_x/xi)^2 + (c22 xi_y/xi)^2),
//   creep stiffness C pi a^2 b passed to the existing PolachContact / energy_creep_force on
//   the combined creepage xi = |(xi_x, xi_y)|; F_x = F xi_x / xi, F_y = F xi_y / xi.
//   c11 = 4.12, c22 = 3.67: Kalker's coefficients at a/b = 1, nu = 0.25 (their a/b
//   dependence is not tabulated yet). Spin neglected (every adhesion model).
//   Adhesion models per zone: Polach; energy-based cleaning (adhesion_energy.hpp); hysteretic
//   transition (adhesion_hysteretic.hpp) with one lag state per wheelset appended after the
//   79 states (hysteresis_index) only when the track has a hysteretic zone.
//
// Suspensions (linear spring-dampers with preload, per element, in the track frame at the
//   element's station): primary per axlebox (x, y, z), secondary per air spring (x, y, z),
//   secondary lateral damper and lateral bump stop (clearance, stiffness) per bogie,
//   anti-roll bar (roll moment carbody-bogie) per bogie, two anti-yaw dampers per bogie with
//   a blow-off force, traction rod (x) per bogie. Preloads make q = 0 the static equilibrium
//   on straight level track: air spring m_c g / 4, axlebox (m_c + 2 m_b) g / 8.
//
// State y (size 39 + 10 n, n = 4; + n hysteresis lags with a hysteretic zone, indices 79..82):
//   y[0] s, y[1] path, y[2] v, y[3] b_tr, y[4] p_d     (as in the longitudinal model)
//   carbody: y[5..9] = (y, z, phi, theta, psi), y[10..14] their rates
//   bogie j: base 15 + 12 j: (x, y, z, phi, theta, psi), then the six rates
//   wheelset i: base 39 + 10 i: y, psi, y', psi', phi (rotation angle), omega, p_c, x_R, x_S, T_d
#pragma once

#include <memory>
#include <vector>

#include "odosil/plant/contact/contact_geometry.hpp"
#include "odosil/plant/contact/contact_polach.hpp"
#include "odosil/plant/core/vehicle_model.hpp"
#include "odosil/plant/track/track.hpp"
#include "odosil/plant/track/track_geometry.hpp"
#include "odosil/plant/vehicle/drivetrain.hpp"
#include "odosil/plant/vehicle/drivetrain_vehicle_model.hpp"
#include "odosil/plant/vehicle/vehicle3d_params.hpp"
#include "odosil/plant/vehicle/vehicle_params.hpp"

namespace odosil::plant {

// Vehicle3dParams (bodies, suspensions, contact constants) lives in vehicle3d_params.hpp so
// that the plant input can carry it (vehicle.full3d); track_geometry_params() is in track.hpp.

/// Test switches (MuJoCo-style flags): scale the suspensions to make them rigid.
struct Vehicle3dSwitches {
  double primary_stiffness_factor = 1.0;    ///< stiffness x factor, damping x sqrt(factor)
  double secondary_stiffness_factor = 1.0;
  bool dampers = true;                      ///< false: every damper off (free-vibration tests)
  /// All suspensions made rigid (factor 1e3 on both): the steady-curve test's rigid vehicle.
  static Vehicle3dSwitches rigid() { Vehicle3dSwitches s; s.primary_stiffness_factor = s.secondary_stiffness_factor = 1e3; return s; }
};

/// Forces of the rails on one wheelset.
struct WheelsetContactState {
  double normal_N[2] = {0, 0};       ///< N_L, N_R
  double creep_x_N[2] = {0, 0};      ///< longitudinal creep force on each wheel, + forward
  double creep_y_N[2] = {0, 0};      ///< lateral creep force in the contact plane
  double creepage_x[2] = {0, 0};
  double creepage_y = 0.0;
  double mu[2] = {0, 0};
  double rolling_radius_m[2] = {0, 0};
  double contact_angle_rad[2] = {0, 0};
  double point_Y_m[2] = {0, 0};      ///< contact point, lateral from the axle centre
  double point_Z_m[2] = {0, 0};      ///< contact point, vertical from the axle centre (< 0)
  double force_track_N[3] = {0, 0, 0};  ///< resultant on the wheelset in the track frame (x, y, z)
  double moment_z_Nm = 0.0;          ///< yaw moment of the contact forces about the axle centre
  double moment_x_Nm = 0.0;          ///< roll moment about the axle centre
  double vertical_load_N[2] = {0, 0};  ///< z components of each wheel's contact forces, tread + flange (wheel loads Q)
  double lateral_force_N[2] = {0, 0};  ///< Y components of each wheel's contact forces, tread + flange (the wheel's Y)
  double creepage_abs[2] = {0, 0};     ///< |(xi_x, xi_y)| of each tread point (the hysteretic law's input)
  double creep_stiffness_N[2] = {0, 0};  ///< Polach's K = C pi a^2 b of each tread point (contact_polach.hpp)
  // Flange (second) point of each wheel, elastic (Hertz):
  double flange_normal_N[2] = {0, 0};
  double flange_creep_x_N[2] = {0, 0};
  double flange_creep_y_N[2] = {0, 0};
  double flange_creepage_x[2] = {0, 0};    ///< longitudinal creepage at the flange point (0 while the gap is open)
  double flange_angle_rad[2] = {0, 0};
  double flange_radius_m[2] = {0, 0};       ///< rolling radius at the flange point
  double flange_penetration_m[2] = {0, 0};  ///< normal approach of the flange (0 while the gap is open)
};

/// Rigid-contact wheelset on the contact table: normal forces from the vertical and roll
/// balance, Hertz + Polach tangential forces (equations in the file comment).
class WheelRailContact {
 public:
  /// static_wheel_load_N: the vehicle's weight per wheel, the load at which the tread's
  /// two-point contacts are shared elastically (below); 0 keeps the rigid table's jumps.
  WheelRailContact(const Vehicle3dParams& p, const ContactParams& law, double wheel_radius_m,
                   double static_wheel_load_N = 0.0);
  /// Lateral half-widths [m] over which each tread jump of the rigid table (one per wheel and
  /// side of the table) is shared elastically; empty without a static wheel load.
  const std::vector<double>& two_point_half_widths_m() const { return two_point_half_widths_m_; }
  /// y_m lateral shift, yaw, their rates; v_w wheelset speed along the track; omega
  /// rotation speed; kappa track curvature; zone the adhesion zone; ext_z_N, ext_mx_Nm
  /// the external vertical force (z up) and roll moment on the wheelset that the normal
  /// forces must balance (suspension + weight + inertia).
  /// lagged_creepage: the wheelset's hysteresis state xi_h (adhesion_hysteretic.hpp), used
  /// by a kHysteretic zone only.
  WheelsetContactState solve(double y_m, double yaw_rad, double vy_mps, double vyaw_rps, double v_w_mps,
                             double omega_rps, double kappa_1pm, const AdhesionZone& zone,
                             double ext_z_N, double ext_mx_Nm, double lagged_creepage = 0.0) const;
  /// Axle-centre height and roll of the constrained wheelset at lateral shift y [m], [rad]
  /// (height relative to the centred wheelset) and their slopes d/dy.
  void constraint(double y_m, double& dz_m, double& roll_rad, double& dz_dy, double& droll_dy) const;
  const ContactTable& table() const { return *table_; }

 private:
  struct Row {  // one table row in SI, per wheel [0] left, [1] right
    double y, roll, z, r[2], delta[2], Y[2], Z[2], B[2];
    // flange point: rolling radius, angle, position, signed gap along the wheelset normal
    // (< 0: penetration of the rigid flange), transverse relative curvature
    double rf[2], deltaf[2], Yf[2], Zf[2], gapf[2], Bf[2];
  };
  Row row_at(double y_m) const;
  void share_tread_jumps(double static_wheel_load_N);
  Vehicle3dParams p_;
  ContactParams law_;
  std::shared_ptr<const ContactTable> table_;
  std::vector<Row> rows_;
  std::vector<double> two_point_half_widths_m_;
  double z0_m_ = 0.0;
};

class Vehicle3dModel final : public DrivetrainVehicleModel {
 public:
  static constexpr int kWheelsets = 4;
  static constexpr int kCarbody = 5;            ///< first carbody position state
  static constexpr int kBogie0 = 15;            ///< first state of bogie 0
  static constexpr int kStatesPerBogie = 12;
  static constexpr int kWheelset0 = 39;         ///< first state of wheelset 0
  static constexpr int kStatesPerWheelset = 10;
  static constexpr int kBaseStates = kWheelset0 + kStatesPerWheelset * kWheelsets;  ///< 79
  enum WheelsetState { kY = 0, kYaw = 1, kVy = 2, kVyaw = 3, kPhi = 4, kOmega = 5, kCylinder = 6,
                       kEvr = 7, kEvs = 8, kTorque = 9 };
  static int index(int wheelset, WheelsetState s) { return kWheelset0 + kStatesPerWheelset * wheelset + s; }
  static_assert(Drivetrain::is_axle_block(kPhi, kOmega, kCylinder, kEvr, kEvs, kTorque), "drivetrain.hpp");

  /// vehicle.wheelsets must have 4 entries (Bo-Bo); the geometry must outlive the model.
  Vehicle3dModel(const VehicleParams& vehicle, const TrainParams& train, const Track& zones,
                 const TrackGeometry& geometry, const Vehicle3dParams& p = Vehicle3dParams(),
                 const Vehicle3dSwitches& sw = Vehicle3dSwitches(),
                 const double imu_lever_arm_m[3] = nullptr);

  /// 79, plus one hysteresis state per wheelset (index hysteresis_index) when the track has a
  /// hysteretic adhesion zone.
  int state_size() const override { return kBaseStates + (hysteresis_ ? kWheelsets : 0); }
  bool has_hysteresis_states() const { return hysteresis_; }
  static int hysteresis_index(int wheelset) { return kBaseStates + wheelset; }
  int num_wheelsets() const override { return kWheelsets; }
  int wheel_angle_index(int i) const override { return index(i, kPhi); }
  double wheel_speed_mps(const double* y, int i) const override { return y[index(i, kOmega)] * drive_.radius_m(i); }

  void initial_state(double v0_mps, const DriverCommand& cmd, double* y) const override;
  void derivatives(double t_s, const double* y, const DriverCommand& cmd, double* ydot) const override;
  void outputs(double t_s, const double* y, const DriverCommand& cmd, ModelOutputs& out) const override;
  std::vector<double> abs_tolerances() const override;
  double position_m(const double* y) const override { return y[0]; }
  double speed_mps(const double* y) const override { return y[2]; }

  double hold_margin_N(const double* y, const DriverCommand& cmd) const override;
  void latch(double* y) override;

  double resistance_N(double s_m, double v_mps) const override;

  /// Everything a step computes, for tests and outputs.
  struct Detail {
    WheelsetContactState contact[kWheelsets];
    double accel_track_mps2[3] = {0, 0, 0};     ///< carbody CG acceleration, track frame, incl. a_y, a_z
    double gravity_track_mps2[3] = {0, 0, 0};   ///< g_t at the carbody
    double carbody_qdd[5] = {0, 0, 0, 0, 0};    ///< relative accelerations of the carbody
  };
  void evaluate(const double* y, const DriverCommand& cmd, double* ydot, Detail* d) const;
  double bogie_mass_kg() const { return m_bogie_kg_; }
  const WheelRailContact& contact() const { return *contact_; }

 private:
  // The steps of evaluate(), in order (vehicle3d_model.cpp).
  struct Bodies;
  void place_bodies(const double* y, Bodies& B) const;
  void secondary_suspension_forces(Bodies& B) const;
  void primary_suspension_forces(Bodies& B) const;
  void wheelset_contacts(const double* y, Bodies& B, double* ydot, Detail& D) const;
  double longitudinal_rates(const double* y, Bodies& B, double* ydot) const;
  void body_rates(const Bodies& B, double vdot, double* ydot, Detail& D) const;

  // Constant (from the scenario); the drivetrain, its inputs and the latch are
  // DrivetrainVehicleModel's:
  const Track& zones_;
  const TrackGeometry& geo_;
  const Vehicle3dParams p_;
  const Vehicle3dSwitches sw_;
  std::unique_ptr<const WheelRailContact> contact_;
  double lever_arm_m_[3] = {0, 0, 0};
  double m_bogie_kg_ = 0.0;
  bool hysteresis_ = false;
};

}  // namespace odosil::plant
