// Plant input: the validated contents of plant_input.json (docs/interfaces.md, "Plant input").
// Every field is SI; the unit is in the field name. parse_plant_input() checks every key
// (unknown, missing, wrong type, out of range) and throws InputError naming the key path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "odosil/plant/can_bus.hpp"
#include "odosil/plant/sensor_params.hpp"
#include "odosil/plant/track_geometry.hpp"
#include "odosil/plant/track_irregularity.hpp"
#include "odosil/plant/vehicle3d_params.hpp"

namespace odosil::plant {

/// Bad plant input; what() is the full message "FILE: key.path: expected ..., got ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Davis resistance R(v) = a + b*|v| + c*v^2, opposing motion [N].
struct DavisParams {
  double a_N = 0.0;
  double b_N_per_mps = 0.0;
  double c_N_per_mps2 = 0.0;
};

struct WheelsetParams {
  double wheel_diameter_m = 0.92;
  double inertia_kgm2 = 200.0;  ///< polar inertia about the axle, incl. reduced drive inertia
  bool powered = false;
  bool braked = false;
};

/// Polach's creep-force law parameters (Wear 258, 2005).
struct ContactParams {
  double kA = 1.0;                  ///< reduction factor in the adhesion area [-]
  double kS = 0.4;                  ///< reduction factor in the slip area [-]
  double A = 0.4;                   ///< ratio mu_inf / mu0 [-]
  double B_s_per_m = 0.6;           ///< exponential rate of friction decrease with slip velocity [s/m]
  double creep_stiffness_N = 1.5e7; ///< K = C*pi*a^2*b/4: Polach's stiffness term [N]
  double v_reg_mps = 0.1;           ///< creepage denominator floor [m/s]
};

/// Traction drive of a powered axle and its anti-slip controller.
struct AntiSlipParams {
  double control_period_s = 0.01;       ///< controller sample period
  double slip_threshold_min_mps = 0.5;  ///< speed criterion: omega*r - v_ref above max(min, fraction*v_ref)
  double slip_threshold_fraction = 0.05;
  double accel_threshold_mps2 = 2.0;    ///< acceleration criterion: peripheral acceleration above this
  double ref_accel_max_mps2 = 1.2;      ///< reference speed may rise at most this fast
  double torque_reduced_fraction = 0.2; ///< torque factor set when slip is detected [-]
  double torque_ramp_per_s = 0.5;       ///< factor given back at this rate once slip ends [1/s]
};

struct TractionParams {
  double max_torque_per_axle_Nm = 0.0;
  double max_power_per_axle_W = 0.0;
  double torque_time_constant_s = 0.3;  ///< first-order rise/fall of the motor torque
  double motor_inertia_kgm2 = 0.0;      ///< rotor inertia; reduced to the axle as J*i^2
  double gear_ratio = 1.0;              ///< motor speed / axle speed [-]
  AntiSlipParams anti_slip;
};

/// Wheel slide protection: reference speed, logic table, periodic release.
struct WspParams {
  double control_period_s = 0.01;
  double min_speed_mps = 1.5;           ///< below this reference speed the WSP leaves the brake alone
  double slip_threshold_min_mps = 0.5;  ///< speed criterion: v_ref - omega*r above max(min, fraction*v_ref)
  double slip_threshold_fraction = 0.1;
  double decel_threshold_mps2 = 2.5;    ///< acceleration criterion: peripheral deceleration above this
  double accel_threshold_mps2 = 1.0;    ///< acceleration criterion: peripheral re-acceleration above this
  double ref_decel_max_mps2 = 1.5;      ///< reference speed may fall at most this fast
  double ref_accel_max_mps2 = 0.5;      ///< ... and rise at most this fast
  double release_period_s = 3.0;        ///< one axle released in turn, every period
  double release_min_duration_s = 0.3;
  double release_max_duration_s = 1.5;
  double release_end_accel_mps2 = 0.3;  ///< a release ends when the axle no longer accelerates
};

/// Pneumatic brake: distributor -> per-axle EVR/EVS -> cylinder -> clamp force -> torque.
struct BrakeParams {
  double service_pressure_Pa = 3.8e5;   ///< cylinder pressure at full-service demand 1
  double emergency_pressure_Pa = 3.8e5; ///< cylinder pressure in emergency
  double distributor_fill_time_constant_s = 1.0;
  double distributor_empty_time_constant_s = 1.5;
  double evr_time_constant_s = 0.03;    ///< EVR opening/closing lag (holds / restores pressure)
  double evs_time_constant_s = 0.03;    ///< EVS opening/closing lag (vents)
  double cylinder_fill_time_constant_s = 0.2;  ///< cylinder filling through the open EVR
  double cylinder_vent_time_constant_s = 0.2;  ///< cylinder venting through the EVS orifice
  double clamp_force_per_pressure_N_per_Pa = 0.27;  ///< pad clamping force per cylinder pressure
  double friction_radius_m = 0.25;      ///< effective radius of the pad friction force
  double pad_mu = 0.35;                 ///< pad friction coefficient at standstill [-]
  double pad_mu_speed_a_s_per_m = 0.0;  ///< mu_pad(v) = pad_mu (1 + a|v|) / (1 + b|v|)
  double pad_mu_speed_b_s_per_m = 0.0;
  WspParams wsp;
};

/// vehicle.model: which VehicleModel runs (longitudinal_model.hpp or vehicle3d_model.hpp).
enum class VehicleModelKind { kLongitudinal, kFull3d };

struct VehicleParams {
  std::string name;
  double mass_kg = 0.0;
  std::vector<WheelsetParams> wheelsets;  ///< leading first
  DavisParams davis;
  TractionParams traction;
  BrakeParams brake;
  ContactParams contact;
  /// Tightest horizontal curve the vehicle can run [m] (vehicle.min_curve_radius_m,
  /// optional; default 150 m): track.horizontal is checked against it.
  double min_curve_radius_m = 150.0;
};

struct TrainParams {
  double trailing_mass_kg = 0.0;
  DavisParams trailing_davis;
  double trailing_brake_decel_mps2 = 0.0;
};

struct GradientZone {
  double from_m = 0.0;
  double permille = 0.0;  ///< rise per along-track distance, positive uphill towards +s [1e-3]
};

enum class AdhesionModel { kPolach, kEnergy, kHysteretic };

struct AdhesionZone {
  double from_m = 0.0;
  AdhesionModel model = AdhesionModel::kPolach;
  double mu = 0.3;    ///< polach: Polach's mu0, friction coefficient at zero slip velocity; hysteretic: static mu_s [-]
  double mu_d = 0.06; ///< energy: degraded friction coefficient [-]
  double mu_r = 0.28; ///< energy: recovered friction coefficient [-]
  // hysteretic (full3d only; law in adhesion_hysteretic.hpp):
  double mu_k = 0.03;             ///< kinematic friction coefficient reached at large creepage [-]
  double creepage_c = 0.005;      ///< creepage of maximum adhesion (estimate) [-]
  double slope = 0.3;             ///< exponential slope of the transition per unit relative creepage (estimate) [-]
  double time_constant_s = 0.1;   ///< lag of the creepage seen by the law: xi - tau xi' (estimate) [s]
};

struct TrackParams {
  double length_m = 0.0;
  std::vector<GradientZone> gradient;  ///< from_m strictly increasing, first at 0
  std::vector<AdhesionZone> adhesion;  ///< from_m strictly increasing, first at 0
  std::vector<BaliseGroup> balises;    ///< track.balises (optional), position_m increasing
  std::vector<RadarSurfaceZone> radar_surface = {RadarSurfaceZone{}};  ///< optional; default ballast
  std::vector<GnssZone> gnss_available = {GnssZone{}};                 ///< optional; default available
  /// track.horizontal (optional): alignment elements; empty = a straight of length_m.
  std::vector<AlignmentElement> horizontal;
  /// track.vertical (optional, instead of track.gradient): gradient breaks with vertical-curve
  /// radii; empty = the gradient zones as sharp breaks.
  std::vector<GradientBreak> vertical;
  /// track.irregularities (optional): imposed rail displacements, full3d model only.
  TrackIrregularityParams irregularities;
  /// Validation limits of the geometry (min radius from the vehicle; see track.hpp).
  TrackGeometryLimits limits;
};

/// kReversal: the cab's direction handle (driver.hpp): full-service brake to standstill if
/// moving, then the direction of travel flips and the brake is held until the condition.
enum class PhaseMode { kTraction, kCruise, kCoast, kBrake, kEmergency, kHold, kReversal };
enum class UntilKind { kSpeed, kDistance, kTime, kDuration, kStandstill };

struct Phase {
  PhaseMode mode = PhaseMode::kCoast;
  double effort = 0.0;  ///< traction: fraction of the traction limit [0..1]
  double demand = 0.0;  ///< brake: fraction of the brake limit [0..1]; hold and reversal use 1.0
  UntilKind until = UntilKind::kDuration;
  double until_value = 0.0;  ///< [m/s], [m], [s] or [s] by `until`; unused for standstill
};

struct DriverParams {
  double initial_speed_mps = 0.0;
  /// Track position of the reference point at t = 0 (driver.initial_position_m, optional) [m]:
  /// zone maps, balises and faults by position are in track positions; the truth's s_m is the
  /// signed displacement since the start, s_track - initial_position_m.
  double initial_position_m = 0.0;
  std::vector<Phase> phases;
};

struct TachometerParams {
  int wheelset = 0;
  int pulses_per_rev = 200;
  double tooth_error_sigma_rad = 0.0;  ///< tooth-spacing error, 1 sigma (optional key)
  double tooth_error_max_rad = 0.0;    ///< its bound (optional key; 0: only the 0.45 Delta clip)
};

/// IMU error model (plant/include/odosil/plant/imu.hpp has the equations). Noise terms use
/// the IEEE Std 952 Allan-variance coefficients: white noise N (sigma_A(tau) = N/sqrt(tau)),
/// bias random walk K (sigma_A(tau) = K*sqrt(tau/3)).
struct ImuParams {
  double rate_hz = 200.0;
  double lever_arm_m[3] = {0.0, 0.0, 0.0};
  double mounting_rpy_rad[3] = {0.0, 0.0, 0.0};  ///< sensor axes relative to the carbody (roll, pitch, yaw)
  double latency_s = 0.0;                        ///< sample instant to frame ready for transmission
  double accel_noise_density_mps2_per_rthz = 0.0;   ///< N of the accelerometer [m/s^2/sqrt(Hz)]
  double accel_bias_mps2[3] = {0.0, 0.0, 0.0};       ///< fixed turn-on bias [m/s^2]
  double accel_bias_turn_on_sigma_mps2 = 0.0;       ///< random turn-on bias, drawn per run [m/s^2]
  double accel_bias_random_walk_mps2_per_rts = 0.0;  ///< K of the accelerometer [m/s^2/sqrt(s)]
  double accel_scale_factor[3] = {0.0, 0.0, 0.0};    ///< relative scale factor error per axis
  double accel_lsb_mps2 = 0.0;                       ///< sensor resolution (0: none) [m/s^2]
  double accel_range_mps2 = 1e9;                     ///< full scale, values clip at +/- [m/s^2]
  double gyro_noise_density_rps_per_rthz = 0.0;      ///< N of the gyroscope [rad/s/sqrt(Hz)]
  double gyro_bias_rps[3] = {0.0, 0.0, 0.0};
  double gyro_bias_turn_on_sigma_rps = 0.0;
  double gyro_bias_random_walk_rps_per_rts = 0.0;    ///< K of the gyroscope [rad/s/sqrt(s)]
  double gyro_scale_factor[3] = {0.0, 0.0, 0.0};
  double gyro_lsb_rps = 0.0;
  double gyro_range_rps = 1e9;
};

struct PlantInput {
  std::string scenario;
  std::int64_t seed = 0;
  double cycle_s = 0.01;
  double max_duration_s = 900.0;
  VehicleParams vehicle;
  TrainParams train;
  TrackParams track;
  DriverParams driver;
  std::vector<TachometerParams> tachometers;
  ImuParams imu;
  std::int64_t can_bitrate_bps = 500000;
  std::vector<CanFault> can_faults;  ///< sensors.can.faults (optional key), see can_bus.hpp
  RadarParams radar;                 ///< sensors.radar (optional key: absent = no radar)
  BtmParams btm;                     ///< sensors.btm (optional key)
  GnssParams gnss;                   ///< sensors.gnss (optional key: absent = no GNSS)
  std::vector<SensorFault> sensor_faults;  ///< sensors.faults (optional key)
  bool wsp_enabled = true;        ///< switches.wsp
  bool anti_slip_enabled = true;  ///< switches.anti_slip
  VehicleModelKind vehicle_model = VehicleModelKind::kLongitudinal;  ///< vehicle.model (optional)
  Vehicle3dParams vehicle3d;  ///< vehicle.full3d (optional; every key optional, defaults hs-bobo)
};

/// Bounds of a plant input document (docs/interfaces.md, "Plant input"). A real input is a
/// few kB and nested 5 deep (track.irregularities.alignment.samples_m[]); the bounds are
/// far above that and keep the parser's memory and stack bounded whatever the bytes are
/// (a file, /dev/zero, a pipe that never ends). Beyond them the input is an InputError.
inline constexpr std::size_t kMaxInputBytes = 64U * 1024U * 1024U;  ///< 64 MiB
inline constexpr std::size_t kMaxInputDepth = 64;  ///< arrays and objects inside each other

/// Parses and validates a plant input document. `file_label` prefixes error messages.
/// Every problem, including bytes that are not JSON, too deep a nesting, a number that
/// does not fit a double and a document above kMaxInputBytes, is an InputError naming the
/// file and the place (the key path, or the byte offset, line and column); nothing else
/// is thrown for any input (fuzz/fuzz_plant_input.cpp checks it).
PlantInput parse_plant_input_text(const std::string& text, const std::string& file_label);
/// Reads FILE (at most kMaxInputBytes + 1 bytes of it) and parses it; a missing,
/// unreadable or too large file is an InputError too.
PlantInput parse_plant_input_file(const std::string& path);

}  // namespace odosil::plant
