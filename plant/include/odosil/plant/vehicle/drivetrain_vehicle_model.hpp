// What both vehicle models share (longitudinal_model.hpp, vehicle3d_model.hpp): the Drivetrain
// they own (drivetrain.hpp), the controllers' discrete inputs to it (the WSP's valve commands
// and the anti-slip's torque factors, wsp.hpp, held constant over a solver segment), the
// standstill latch's flag, and the VehicleModel overrides that only forward to those. A model
// derives from DrivetrainVehicleModel and adds its own states, rates and outputs; it places
// the drivetrain's per-axle states in its state vector by the DrivetrainLayout it passes.
#pragma once

#include <cstddef>

#include "odosil/plant/core/vehicle_model.hpp"
#include "odosil/plant/vehicle/drivetrain.hpp"
#include "odosil/plant/vehicle/vehicle_params.hpp"

namespace odosil::plant {

class DrivetrainVehicleModel : public VehicleModel {
 public:
  double wheel_radius_m(int i) const override { return drive_.radius_m(i); }

  bool latched() const override { return latched_; }
  double standstill_speed_mps() const override { return kCoulombSpeed_mps; }
  void release() override { latched_ = false; }

  double equivalent_mass_kg() const override { return drive_.equivalent_mass_kg(); }
  double traction_force_limit_N(double v_mps) const override { return drive_.traction_force_limit_N(v_mps); }
  double brake_force_limit_N() const override { return drive_.brake_force_limit_N(); }

  // Discrete inputs of the controllers (held constant over a solver segment).
  void set_valve_command(int wheelset, ValveCommand c) override { inputs_.valve[axle(wheelset)] = c; }
  ValveCommand valve_command(int wheelset) const override { return inputs_.valve[axle(wheelset)]; }
  void set_torque_factor(int wheelset, double k) override { inputs_.torque_factor[axle(wheelset)] = k; }
  double torque_factor(int wheelset) const override { return inputs_.torque_factor[axle(wheelset)]; }

  const Drivetrain& drivetrain() const { return drive_; }
  double total_mass_kg() const { return drive_.total_mass_kg(); }

 protected:
  /// ``axles`` controller inputs (every valve in fill, torque factors 1).
  DrivetrainVehicleModel(const VehicleParams& vehicle, const TrainParams& train, DrivetrainLayout layout,
                         std::size_t axles)
      : drive_(vehicle, train, layout), inputs_(axles) {}

  // Constant (from the scenario):
  const Drivetrain drive_;
  // Changing between solver segments:
  DrivetrainInputs inputs_;
  bool latched_ = false;

 private:
  static std::size_t axle(int wheelset) { return static_cast<std::size_t>(wheelset); }
};

}  // namespace odosil::plant
