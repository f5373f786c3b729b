// The ranges the plant input shares with the harness and the firmware's parameters: one
// range per physical quantity (harness/src/odosil/limits.py, whose source is the firmware's
// parameter check, firmware/src/odo_params.c, and its speed bound ODO_CFG_V_MAX_MPS), so that
// a value the harness accepts the plant and the firmware accept. tests/harness/
// test_contract_ranges.py reads these and fails when one differs from the harness's.
#ifndef ODOSIL_PLANT_INPUT_LIMITS_HPP
#define ODOSIL_PLANT_INPUT_LIMITS_HPP

#include <cstdint>

namespace odosil::plant::input_detail {

constexpr double kWheelDiameterMinM = 0.3;        ///< true rolling diameter [m]
constexpr double kWheelDiameterMaxM = 1.5;
constexpr std::int64_t kPulsesPerRevMin = 1;      ///< tachometer pulses per revolution
constexpr std::int64_t kPulsesPerRevMax = 1024;
constexpr double kCycleMinS = 1e-3;               ///< the tick: the firmware's cycle [s]
constexpr double kCycleMaxS = 0.1;
constexpr double kSpeedMaxMps = 125.0;            ///< driver speeds, either direction [m/s]

}  // namespace odosil::plant::input_detail

#endif  // ODOSIL_PLANT_INPUT_LIMITS_HPP
