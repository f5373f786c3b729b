// Plant input: the validated contents of plant_input.json (docs/interfaces.md, "Plant input").
// Every field is SI; the unit is in the field name. parse_plant_input() checks every key
// (unknown, missing, wrong type, out of range) and throws InputError naming the key path.
// This is the edge between the file and the physics: PlantInput only gathers the plain
// parameter structs of vehicle_params.hpp, track_params.hpp, driver_params.hpp,
// sensor_params.hpp, can_fault.hpp and vehicle3d_params.hpp, which the models and sensors
// include instead of this header (no JSON, no generated LCM type).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "odosil/plant/core/driver_params.hpp"
#include "odosil/plant/io/can_fault.hpp"
#include "odosil/plant/sensors/sensor_params.hpp"
#include "odosil/plant/track/track_params.hpp"
#include "odosil/plant/vehicle/vehicle3d_params.hpp"
#include "odosil/plant/vehicle/vehicle_params.hpp"

namespace odosil::plant {

/// Bad plant input; what() is the full message "FILE: key.path: expected ..., got ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// vehicle.model: which VehicleModel runs (longitudinal_model.hpp or vehicle3d_model.hpp).
enum class VehicleModelKind { kLongitudinal, kFull3d };

struct PlantInput {
  std::string scenario;
  std::int64_t seed = 0;
  double cycle_s = 0.01;
  double max_duration_s = 900.0;
  /// switches.end_at_max_duration: max_duration_s ends the run as a finished one even where the
  /// last phase has not ended (a generated scenario whose train cannot stop); default false, and
  /// then reaching it is an error (exit 1).
  bool end_at_max_duration = false;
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
