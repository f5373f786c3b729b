// Plant input: the vehicle (vehicle.*, with vehicle.full3d) and the trailing train (train.*).
#include "input_limits.hpp"
#include "input_reader.hpp"

namespace odosil::plant::input_detail {
namespace {

void read_vehicle3d(const Reader& r, const json& v, Vehicle3dParams& P) {
  const std::string p = "vehicle.full3d";
  const json& j = r.sub(v, "vehicle", "full3d",
                        {"carbody_mass_kg", "carbody_inertia_kgm2", "wheelset_mass_kg", "wheelset_inertia_kgm2",
                         "bogie_inertia_kgm2", "bogie_distance_m", "bogie_wheelbase_m", "carbody_cg_height_m",
                         "bogie_cg_height_m", "secondary_height_m", "traction_rod_height_m", "coupler_height_m",
                         "coupler_half_length_m", "primary_half_spacing_m", "secondary_half_spacing_m",
                         "yaw_damper_half_spacing_m", "primary_k_N_per_m", "primary_c_Ns_per_m",
                         "secondary_k_N_per_m", "secondary_c_Ns_per_m", "secondary_lateral_damper_Ns_per_m",
                         "bump_stop_clearance_m", "bump_stop_k_N_per_m", "anti_roll_bar_Nm_per_rad",
                         "yaw_damper_Ns_per_m", "yaw_damper_blow_off_N", "traction_rod_k_N_per_m",
                         "traction_rod_c_Ns_per_m", "young_modulus_Pa", "poisson_ratio", "shear_modulus_Pa",
                         "kalker_c11", "kalker_c22", "rail_inclination"});
  auto num = [&](const char* key, double& out, double lo, double hi, bool lo_open) {
    if (j.contains(key)) out = r.number(j, p, key, lo, hi, lo_open);
  };
  auto vec = [&](const char* key, double* out, std::size_t n, double lo, double hi) {
    if (!j.contains(key)) return;
    const json& a = r.array(j, p, key, n, n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string pi = Reader::join(p, key) + "[" + std::to_string(i) + "]";
      std::string expected = "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      if (!a[i].is_number() || !std::isfinite(a[i].get<double>()) || a[i].get<double>() < lo || a[i].get<double>() > hi)
        r.fail(pi, expected, &a[i]);
      out[i] = a[i].get<double>();
    }
  };
  num("carbody_mass_kg", P.carbody_mass_kg, 0.0, kInf, true);
  vec("carbody_inertia_kgm2", P.carbody_inertia_kgm2, 3, 1e-3, 1e9);
  num("wheelset_mass_kg", P.wheelset_mass_kg, 0.0, kInf, true);
  vec("wheelset_inertia_kgm2", P.wheelset_inertia_kgm2, 2, 1e-3, 1e7);
  vec("bogie_inertia_kgm2", P.bogie_inertia_kgm2, 3, 1e-3, 1e8);
  if (j.contains("bogie_distance_m")) P.bogie_half_distance_m = 0.5 * r.number(j, p, "bogie_distance_m", 0.0, 100.0, true);
  if (j.contains("bogie_wheelbase_m")) P.half_wheelbase_m = 0.5 * r.number(j, p, "bogie_wheelbase_m", 0.0, 10.0, true);
  num("carbody_cg_height_m", P.carbody_cg_height_m, 0.0, 10.0, true);
  num("bogie_cg_height_m", P.bogie_cg_height_m, 0.0, 5.0, true);
  num("secondary_height_m", P.secondary_height_m, 0.0, 10.0, true);
  num("traction_rod_height_m", P.traction_rod_height_m, 0.0, 10.0, true);
  num("coupler_height_m", P.coupler_height_m, 0.0, 10.0, true);
  num("coupler_half_length_m", P.coupler_half_length_m, 0.0, 100.0, true);
  num("primary_half_spacing_m", P.primary_half_spacing_m, 0.0, 3.0, true);
  num("secondary_half_spacing_m", P.secondary_half_spacing_m, 0.0, 3.0, true);
  num("yaw_damper_half_spacing_m", P.yaw_damper_half_spacing_m, 0.0, 3.0, true);
  vec("primary_k_N_per_m", P.primary_k_N_per_m, 3, 1.0, 1e12);
  vec("primary_c_Ns_per_m", P.primary_c_Ns_per_m, 3, 0.0, 1e9);
  vec("secondary_k_N_per_m", P.secondary_k_N_per_m, 3, 1.0, 1e12);
  vec("secondary_c_Ns_per_m", P.secondary_c_Ns_per_m, 3, 0.0, 1e9);
  num("secondary_lateral_damper_Ns_per_m", P.secondary_lateral_damper_Ns_per_m, 0.0, 1e9, false);
  num("bump_stop_clearance_m", P.bump_stop_clearance_m, 0.0, 1.0, false);
  num("bump_stop_k_N_per_m", P.bump_stop_k_N_per_m, 0.0, 1e12, false);
  num("anti_roll_bar_Nm_per_rad", P.anti_roll_bar_Nm_per_rad, 0.0, 1e12, false);
  num("yaw_damper_Ns_per_m", P.yaw_damper_Ns_per_m, 0.0, 1e9, false);
  num("yaw_damper_blow_off_N", P.yaw_damper_blow_off_N, 0.0, 1e9, true);
  num("traction_rod_k_N_per_m", P.traction_rod_k_N_per_m, 0.0, 1e12, true);
  num("traction_rod_c_Ns_per_m", P.traction_rod_c_Ns_per_m, 0.0, 1e9, false);
  num("young_modulus_Pa", P.young_modulus_Pa, 1e9, 1e12, false);
  num("poisson_ratio", P.poisson_ratio, 0.0, 0.5, true);
  num("shear_modulus_Pa", P.shear_modulus_Pa, 1e9, 1e12, false);
  num("kalker_c11", P.kalker_c11, 0.0, 100.0, true);
  num("kalker_c22", P.kalker_c22, 0.0, 100.0, true);
  num("rail_inclination", P.rail_inclination, 0.0, 0.2, false);
}

// track.horizontal, track.vertical, track.irregularities (optional keys; docs/interfaces.md).
void read_wheelsets(const Reader& r, const json& v, PlantInput& in) {
  const json& ws = r.array(v, "vehicle", "wheelsets", 1, 64);
  for (std::size_t i = 0; i < ws.size(); ++i) {
    std::string p = "vehicle.wheelsets[" + std::to_string(i) + "]";
    r.object(ws[i], p, {"wheel_diameter_m", "inertia_kgm2", "powered", "braked"});
    WheelsetParams w;
    w.wheel_diameter_m = r.number(ws[i], p, "wheel_diameter_m", kWheelDiameterMinM, kWheelDiameterMaxM);
    w.inertia_kgm2 = r.number(ws[i], p, "inertia_kgm2", 0.0, kInf, true);
    w.powered = r.boolean(ws[i], p, "powered");
    w.braked = r.boolean(ws[i], p, "braked");
    in.vehicle.wheelsets.push_back(w);
  }
}

void read_traction(const Reader& r, const json& v, PlantInput& in) {
  const std::string tp = "vehicle.traction";
  const json& tr = r.sub(v, "vehicle", "traction",
                         {"max_torque_per_axle_Nm", "max_power_per_axle_W", "torque_time_constant_s",
                          "motor_inertia_kgm2", "gear_ratio", "anti_slip"});
  TractionParams& T = in.vehicle.traction;
  T.max_torque_per_axle_Nm = r.number(tr, tp, "max_torque_per_axle_Nm", 0.0, kInf);
  T.max_power_per_axle_W = r.number(tr, tp, "max_power_per_axle_W", 0.0, kInf);
  T.torque_time_constant_s = r.number(tr, tp, "torque_time_constant_s", 1e-3, 100.0);
  T.motor_inertia_kgm2 = r.number(tr, tp, "motor_inertia_kgm2", 0.0, kInf);
  T.gear_ratio = r.number(tr, tp, "gear_ratio", 0.0, 100.0, true);
  const std::string ap = tp + ".anti_slip";
  const json& as = r.sub(tr, tp, "anti_slip",
                         {"control_period_s", "slip_threshold_min_mps", "slip_threshold_fraction",
                          "accel_threshold_mps2", "ref_accel_max_mps2", "torque_reduced_fraction",
                          "torque_ramp_per_s"});
  AntiSlipParams& A = T.anti_slip;
  A.control_period_s = r.number(as, ap, "control_period_s", 1e-4, 1.0);
  A.slip_threshold_min_mps = r.number(as, ap, "slip_threshold_min_mps", 0.0, 50.0);
  A.slip_threshold_fraction = r.number(as, ap, "slip_threshold_fraction", 0.0, 1.0);
  A.accel_threshold_mps2 = r.number(as, ap, "accel_threshold_mps2", 0.0, 100.0, true);
  A.ref_accel_max_mps2 = r.number(as, ap, "ref_accel_max_mps2", 0.0, 20.0, true);
  A.torque_reduced_fraction = r.number(as, ap, "torque_reduced_fraction", 0.0, 1.0);
  A.torque_ramp_per_s = r.number(as, ap, "torque_ramp_per_s", 0.0, 100.0, true);
}

void read_brake(const Reader& r, const json& v, PlantInput& in) {
  const std::string bp = "vehicle.brake";
  const json& br = r.sub(
      v, "vehicle", "brake",
      {"service_pressure_Pa", "emergency_pressure_Pa", "distributor_fill_time_constant_s",
       "distributor_empty_time_constant_s", "evr_time_constant_s", "evs_time_constant_s",
       "cylinder_fill_time_constant_s", "cylinder_vent_time_constant_s",
       "clamp_force_per_pressure_N_per_Pa", "friction_radius_m", "pad_mu", "pad_mu_speed_a_s_per_m",
       "pad_mu_speed_b_s_per_m", "wsp"});
  BrakeParams& B = in.vehicle.brake;
  B.service_pressure_Pa = r.number(br, bp, "service_pressure_Pa", 0.0, 2e6);
  B.emergency_pressure_Pa = r.number(br, bp, "emergency_pressure_Pa", 0.0, 2e6);
  B.distributor_fill_time_constant_s = r.number(br, bp, "distributor_fill_time_constant_s", 1e-3, 100.0);
  B.distributor_empty_time_constant_s = r.number(br, bp, "distributor_empty_time_constant_s", 1e-3, 100.0);
  B.evr_time_constant_s = r.number(br, bp, "evr_time_constant_s", 1e-4, 10.0);
  B.evs_time_constant_s = r.number(br, bp, "evs_time_constant_s", 1e-4, 10.0);
  B.cylinder_fill_time_constant_s = r.number(br, bp, "cylinder_fill_time_constant_s", 1e-3, 100.0);
  B.cylinder_vent_time_constant_s = r.number(br, bp, "cylinder_vent_time_constant_s", 1e-3, 100.0);
  B.clamp_force_per_pressure_N_per_Pa = r.number(br, bp, "clamp_force_per_pressure_N_per_Pa", 0.0, 100.0);
  B.friction_radius_m = r.number(br, bp, "friction_radius_m", 0.0, 2.0, true);
  B.pad_mu = r.number(br, bp, "pad_mu", 0.0, 1.0);
  B.pad_mu_speed_a_s_per_m = r.number(br, bp, "pad_mu_speed_a_s_per_m", 0.0, 10.0);
  B.pad_mu_speed_b_s_per_m = r.number(br, bp, "pad_mu_speed_b_s_per_m", 0.0, 10.0);
  const std::string wp = bp + ".wsp";
  const json& w = r.sub(br, bp, "wsp",
                        {"control_period_s", "min_speed_mps", "slip_threshold_min_mps",
                         "slip_threshold_fraction", "decel_threshold_mps2", "accel_threshold_mps2",
                         "ref_decel_max_mps2", "ref_accel_max_mps2", "release_period_s",
                         "release_min_duration_s", "release_max_duration_s", "release_end_accel_mps2",
                         "reapply_slip_fraction"});
  WspParams& W = B.wsp;
  W.control_period_s = r.number(w, wp, "control_period_s", 1e-4, 1.0);
  W.min_speed_mps = r.number(w, wp, "min_speed_mps", 0.0, 50.0);
  W.slip_threshold_min_mps = r.number(w, wp, "slip_threshold_min_mps", 0.0, 50.0);
  W.slip_threshold_fraction = r.number(w, wp, "slip_threshold_fraction", 0.0, 1.0);
  W.decel_threshold_mps2 = r.number(w, wp, "decel_threshold_mps2", 0.0, 100.0, true);
  W.accel_threshold_mps2 = r.number(w, wp, "accel_threshold_mps2", 0.0, 100.0, true);
  W.ref_decel_max_mps2 = r.number(w, wp, "ref_decel_max_mps2", 0.0, 20.0, true);
  W.ref_accel_max_mps2 = r.number(w, wp, "ref_accel_max_mps2", 0.0, 20.0, true);
  W.release_period_s = r.number(w, wp, "release_period_s", 0.0, 1000.0, true);
  W.release_min_duration_s = r.number(w, wp, "release_min_duration_s", 0.0, 100.0);
  W.release_max_duration_s = r.number(w, wp, "release_max_duration_s", 0.0, 100.0);
  if (W.release_max_duration_s < W.release_min_duration_s)
    r.fail(wp + ".release_max_duration_s", "a number >= release_min_duration_s", &w["release_max_duration_s"]);
  W.release_end_accel_mps2 = r.number(w, wp, "release_end_accel_mps2", 0.0, 100.0);
  if (w.contains("reapply_slip_fraction"))  // optional: 0 (no slip band) when absent
    W.reapply_slip_fraction = r.number(w, wp, "reapply_slip_fraction", 0.0, 1.0);
}

void read_contact(const Reader& r, const json& v, PlantInput& in) {
  const json& c = r.sub(v, "vehicle", "contact",
                        {"law", "kA", "kS", "A", "B_s_per_m", "creep_stiffness_N", "v_reg_mps"});
  const std::string law = r.string(c, "vehicle.contact", "law");
  if (law != "polach") r.fail("vehicle.contact.law", "\"polach\"", &c["law"]);
  in.vehicle.contact.kA = r.number(c, "vehicle.contact", "kA", 0.0, kInf, true);
  in.vehicle.contact.kS = r.number(c, "vehicle.contact", "kS", 0.0, kInf, true);
  in.vehicle.contact.A = r.number(c, "vehicle.contact", "A", 0.0, 1.0);
  in.vehicle.contact.B_s_per_m = r.number(c, "vehicle.contact", "B_s_per_m", 0.0, kInf);
  in.vehicle.contact.creep_stiffness_N = r.number(c, "vehicle.contact", "creep_stiffness_N", 0.0, kInf, true);
  in.vehicle.contact.v_reg_mps = r.number(c, "vehicle.contact", "v_reg_mps", 1e-4, 10.0);
}

}  // namespace

DavisParams read_davis(const Reader& r, const json& obj, const std::string& path,
                       const std::string& key) {
  const json& d = r.sub(obj, path, key, {"a_N", "b_N_per_mps", "c_N_per_mps2"});
  std::string p = Reader::join(path, key);
  DavisParams out;
  out.a_N = r.number(d, p, "a_N", 0.0, kInf);
  out.b_N_per_mps = r.number(d, p, "b_N_per_mps", 0.0, kInf);
  out.c_N_per_mps2 = r.number(d, p, "c_N_per_mps2", 0.0, kInf);
  return out;
}

void read_vehicle(const Reader& r, const json& doc, PlantInput& in) {
  const json& v = r.sub(doc, "", "vehicle",
                        {"name", "model", "mass_kg", "wheelsets", "davis", "traction", "brake", "contact",
                         "min_curve_radius_m", "full3d"});
  in.vehicle.name = r.string(v, "vehicle", "name");
  if (v.contains("model")) {  // optional: "longitudinal" (default) or "full3d"
    const std::string model = r.string(v, "vehicle", "model");
    if (model == "full3d") in.vehicle_model = VehicleModelKind::kFull3d;
    else if (model != "longitudinal") r.fail("vehicle.model", "\"longitudinal\" or \"full3d\"", &v["model"]);
  }
  in.vehicle.mass_kg = r.number(v, "vehicle", "mass_kg", 0.0, kInf, true);
  read_wheelsets(r, v, in);
  in.vehicle.davis = read_davis(r, v, "vehicle", "davis");
  read_traction(r, v, in);
  read_brake(r, v, in);
  read_contact(r, v, in);
  if (v.contains("min_curve_radius_m"))
    in.vehicle.min_curve_radius_m = r.number(v, "vehicle", "min_curve_radius_m", 1.0, 1e5);
  if (v.contains("full3d")) read_vehicle3d(r, v, in.vehicle3d);
  if (in.vehicle_model == VehicleModelKind::kFull3d) {
    if (in.vehicle.wheelsets.size() != 4)
      r.fail("vehicle.wheelsets", "4 wheelsets with vehicle.model full3d (Bo-Bo)", &v["wheelsets"]);
    const double m_bogies = in.vehicle.mass_kg - in.vehicle3d.carbody_mass_kg - 4.0 * in.vehicle3d.wheelset_mass_kg;
    if (!(m_bogies > 0.0))
      r.fail("vehicle.mass_kg", "a mass above vehicle.full3d.carbody_mass_kg + 4 wheelset_mass_kg (the bogies weigh the rest)",
             &v["mass_kg"]);
  }
}

void read_train(const Reader& r, const json& doc, PlantInput& in) {
  const json& t = r.sub(doc, "", "train",
                        {"trailing_mass_kg", "trailing_davis", "trailing_brake_decel_mps2"});
  in.train.trailing_mass_kg = r.number(t, "train", "trailing_mass_kg", 0.0, kInf);
  in.train.trailing_davis = read_davis(r, t, "train", "trailing_davis");
  in.train.trailing_brake_decel_mps2 = r.number(t, "train", "trailing_brake_decel_mps2", 0.0, 20.0);
}

}  // namespace odosil::plant::input_detail
