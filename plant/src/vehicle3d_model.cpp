#include "odosil/plant/vehicle/vehicle3d_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "odosil/plant/contact/adhesion_energy.hpp"
#include "odosil/plant/contact/adhesion_hysteretic.hpp"
#include "odosil/plant/contact/wheel_rail_profiles.hpp"

namespace odosil::plant {
namespace {

constexpr double kRailContactDistance_m = 1.5;  // s0 of the cant angle (track_geometry.hpp)
/// Tread / flange boundary on the S1002 profile (start of its section C, tread to root):
/// the table's wheelset pose comes from the tread, the flange is loaded elastically.
constexpr double kFlangeBoundaryXi_mm = -26.0;

/// Track quantities at one station.
struct Station {
  double kappa = 0, dkappa = 0, phi = 0, dphi = 0, theta = 0, dtheta = 0;
  double a[3] = {0, 0, 0};  // a_x (unused), a_y, a_z of the track-following point [m/s^2] (without v')
  double g[3] = {0, 0, 0};  // gravity in the track frame
};

Station station(const TrackGeometry& geo, double s, double v) {
  Station st;
  st.kappa = geo.curvature_1pm(s);
  st.dkappa = geo.curvature_1pm(s + 0.5) - geo.curvature_1pm(s - 0.5);
  const double h = geo.cant_m(s);
  st.phi = st.kappa > 0.0 ? -std::asin(h / kRailContactDistance_m)
                          : (st.kappa < 0.0 ? std::asin(h / kRailContactDistance_m) : 0.0);
  st.dphi = geo.cant_rate_radpm(s);
  st.theta = geo.gradient_rad(s);
  st.dtheta = geo.gradient_rate_radpm(s);
  const double v2 = v * v;
  st.a[1] = v2 * st.kappa * std::cos(st.phi);
  st.a[2] = -v2 * st.kappa * std::sin(st.phi) + v2 * st.dtheta;
  st.g[0] = -kGravity_mps2 * std::sin(st.theta);
  st.g[1] = -kGravity_mps2 * std::sin(st.phi) * std::cos(st.theta);
  st.g[2] = -kGravity_mps2 * std::cos(st.phi) * std::cos(st.theta);
  return st;
}

/// A body's small displacements q = (x, y, z, phi, theta, psi) and rates, at its station.
struct Body {
  double q[6] = {0, 0, 0, 0, 0, 0};
  double qd[6] = {0, 0, 0, 0, 0, 0};
  double Q[6] = {0, 0, 0, 0, 0, 0};  // generalised forces accumulated
  const Station* st = nullptr;
};

/// Displacement and velocity of body point p, in the track frame at the point's station.
void point_motion(const Body& b, const double p[3], double d[3], double dd[3]) {
  const double* q = b.q;
  const double* w = b.qd;
  const Station& s = *b.st;
  // + py kappa px: the track frame at the point's station is turned by kappa px against the
  // body's (its yaw there is psi - kappa px), so a body point off the centre line moves
  // longitudinally as the curve turns under the body (issue #19: without it a wheelset in a
  // bogie took no angle of attack in a curve).
  d[0] = q[0] - p[2] * q[4] - p[1] * q[5] + p[1] * s.kappa * p[0];
  d[1] = q[1] - p[2] * q[3] + p[0] * q[5] - 0.5 * s.kappa * p[0] * p[0] + p[2] * s.dphi * p[0];
  d[2] = q[2] + p[1] * q[3] + p[0] * q[4] - 0.5 * s.dtheta * p[0] * p[0] - p[1] * s.dphi * p[0];
  dd[0] = w[0] - p[2] * w[4] - p[1] * w[5];
  dd[1] = w[1] - p[2] * w[3] + p[0] * w[5];
  dd[2] = w[2] + p[1] * w[3] + p[0] * w[4];
}

void apply_force(Body& b, const double p[3], const double F[3]) {
  b.Q[0] += F[0];
  b.Q[1] += F[1];
  b.Q[2] += F[2];
  b.Q[3] += p[1] * F[2] - p[2] * F[1];
  b.Q[4] += p[0] * F[2] - p[2] * F[0];
  b.Q[5] += p[0] * F[1] - p[1] * F[0];
}

/// Spring-damper between point pa of body a (lower) and pb of body b (upper): the force on b
/// is -k (d_b - d_a) - c (v_b - v_a) + preload (z), the opposite on a. Returns the force on b.
void spring(Body& a, const double pa[3], Body& b, const double pb[3], const double k[3],
            const double c[3], double preload_z_N) {
  double da[3], va[3], db[3], vb[3], F[3], Fa[3];
  point_motion(a, pa, da, va);
  point_motion(b, pb, db, vb);
  for (int i = 0; i < 3; ++i) {
    F[i] = -k[i] * (db[i] - da[i]) - c[i] * (vb[i] - va[i]);
    Fa[i] = -F[i];
  }
  F[2] += preload_z_N;
  Fa[2] -= preload_z_N;
  apply_force(b, pb, F);
  apply_force(a, pa, Fa);
}

}  // namespace

// track_geometry_params() is in track.cpp.

// ---------------------------------------------------------------------------------------
// Wheel-rail contact

WheelRailContact::WheelRailContact(const Vehicle3dParams& p, const ContactParams& law,
                                   double wheel_radius_m, double static_wheel_load_N)
    : p_(p), law_(law) {
  WheelsetContactParams cp;
  cp.nominal_rolling_radius_m = wheel_radius_m;
  cp.rail_inclination = p.rail_inclination;
  cp.flange_boundary_xi_mm = kFlangeBoundaryXi_mm;
  table_ = std::make_shared<const ContactTable>(cp);
  const auto joins = uic60::join_arc_lengths_mm();
  // Transverse relative curvature (1/R_rail - k_wheel)/2 at a point [1/m].
  auto transverse = [&](const ContactPoint& c) {
    const double t = std::fabs(c.rail_t_mm);
    const double rail_curv = t <= joins[0] ? 1.0 / 0.300 : (t <= joins[1] ? 1.0 / 0.080 : 1.0 / 0.013);
    const double xi = c.wheel_xi_mm, h = 0.05;
    const double f1 = s1002::slope(xi);
    const double f2 = (s1002::slope(xi + h) - s1002::slope(xi - h)) / (2.0 * h);  // [1/mm]
    const double wheel_curv = 1e3 * f2 / std::pow(1.0 + f1 * f1, 1.5);           // [1/m], > 0 concave
    return 0.5 * (rail_curv - wheel_curv);
  };
  for (const ContactRow& r : table_->rows()) {
    Row row{};
    row.y = r.y_mm * 1e-3;
    row.roll = r.roll_rad;
    row.z = r.z_mm * 1e-3;
    const ContactPoint* pts[2] = {&r.left[0], &r.right[0]};
    for (int w = 0; w < 2; ++w) {
      const ContactPoint& c = *pts[w];
      row.r[w] = c.rolling_radius_m;
      row.delta[w] = c.contact_angle_rad;
      row.Y[w] = (c.track_Y_mm - r.y_mm) * 1e-3;
      row.Z[w] = (c.track_Z_mm - r.z_mm) * 1e-3;
      row.B[w] = transverse(c);
      const ContactPoint& f = w == 0 ? r.left[1] : r.right[1];
      if (f.exists) {
        row.rf[w] = f.rolling_radius_m;
        row.deltaf[w] = f.contact_angle_rad;
        row.Yf[w] = (f.track_Y_mm - r.y_mm) * 1e-3;
        row.Zf[w] = (f.track_Z_mm - r.z_mm) * 1e-3;
        row.gapf[w] = f.gap_mm * 1e-3;
        row.Bf[w] = transverse(f);
      } else {  // no flange minimum on the rail: far from contact
        row.rf[w] = row.r[w];
        row.deltaf[w] = row.delta[w];
        row.Yf[w] = row.Y[w];
        row.Zf[w] = row.Z[w];
        row.gapf[w] = 1.0;
        row.Bf[w] = row.B[w];
      }
    }
    rows_.push_back(row);
  }
  if (static_wheel_load_N > 0.0) share_tread_jumps(static_wheel_load_N);
  z0_m_ = row_at(0.0).z;
}

// Elastic two-point tread contact. Where the rigid table's tread point jumps across the
// profile between two rows (the S1002 tread's own two-point contact: on 1:20 rails from
// xi ~ +6 mm to ~ -16 mm at |y| ~ 6.1 mm, a 1.3 mm step of rolling radius), real wheels
// share the load between both points over the lateral shift in which the second point's gap
// is within the elastic approach: the second point starts to carry load when its gap falls
// below the Hertz approach delta_Q of the wheel load Q on one point, and the first is unloaded
// when its own gap, growing at tan(delta_2) - tan(delta_1) per unit of shift, exceeds delta_Q.
// The quantities of the contact point (rolling radius, angle, position, curvature) go over
// from one branch to the other over y_j +- w, w = delta_Q / |tan delta_2 - tan delta_1|, by a
// C1 (smoothstep) blend of the rows at the window's edges: a load share linear in the shift
// (Hertz's is d^1.5) at the static load (the dynamic load changes w as Q^(2/3)).
// delta_Q = (9 Q^2 / (16 E*^2 R_e))^(1/3), R_e = 1/(2 sqrt(A B)), E* = E / (2 (1 - nu^2))
// (Johnson, Contact Mechanics, 1985, eq. 4.23 with the equivalent radius of the ellipse).
// The wheelset's pose (z, roll: continuous at a rigid jump) is the rigid table's.
void WheelRailContact::share_tread_jumps(double Q_N) {
  const double nu = p_.poisson_ratio;
  const double e_star = p_.young_modulus_Pa / (2.0 * (1.0 - nu * nu));
  const std::vector<Row> rigid = rows_;
  const ContactTable& t = *table_;
  for (int w = 0; w < 2; ++w) {
    for (std::size_t k = 0; k + 1 < rigid.size(); ++k) {
      const ContactPoint& a = w == 0 ? t.rows()[k].left[0] : t.rows()[k].right[0];
      const ContactPoint& b = w == 0 ? t.rows()[k + 1].left[0] : t.rows()[k + 1].right[0];
      if (std::fabs(a.wheel_xi_mm - b.wheel_xi_mm) <= 3.0) continue;  // no jump between these rows
      const double A = 0.5 / rigid[k].r[w];
      const double B = std::max(rigid[k].B[w], 0.2 * A);
      const double Re = 1.0 / (2.0 * std::sqrt(A * B));
      const double delta_Q = std::cbrt(9.0 * Q_N * Q_N / (16.0 * e_star * e_star * Re));
      const double dtan = std::fabs(std::tan(rigid[k + 1].delta[w]) - std::tan(rigid[k].delta[w]));
      if (!(dtan > 1e-6)) continue;
      const double half = delta_Q / dtan;
      two_point_half_widths_m_.push_back(half);
      const double yj = 0.5 * (rigid[k].y + rigid[k + 1].y);
      // Window edges on the rows outside y_j +- half (clamped to the table).
      const double lo_y = yj - half, hi_y = yj + half;
      std::size_t lo = k, hi = k + 1;
      while (lo > 0 && rigid[lo].y > lo_y) --lo;
      while (hi + 1 < rigid.size() && rigid[hi].y < hi_y) ++hi;
      // Edges from the rows as already shared: where two windows overlap (the jump to the
      // flange root and the next one, into the tread's virtual cone), the later blend starts
      // from the earlier one's value, so the rows stay continuous.
      const Row L = rows_[lo];
      const Row H = rows_[hi];
      for (std::size_t i = lo + 1; i < hi; ++i) {
        const double u = (rigid[i].y - L.y) / (H.y - L.y);
        const double sm = u * u * (3.0 - 2.0 * u);
        auto mix = [sm](double x0, double x1) { return x0 + sm * (x1 - x0); };
        Row& r = rows_[i];
        r.r[w] = mix(L.r[w], H.r[w]);
        r.delta[w] = mix(L.delta[w], H.delta[w]);
        r.Y[w] = mix(L.Y[w], H.Y[w]);
        r.Z[w] = mix(L.Z[w], H.Z[w]);
        r.B[w] = mix(L.B[w], H.B[w]);
      }
    }
  }
}

WheelRailContact::Row WheelRailContact::row_at(double y_m) const {
  const double y0 = rows_.front().y, dy = rows_[1].y - rows_[0].y;
  double u = (y_m - y0) / dy;
  const double umax = static_cast<double>(rows_.size() - 1);
  u = std::min(std::max(u, 0.0), umax);
  std::size_t k = static_cast<std::size_t>(u);
  if (k >= rows_.size() - 1) k = rows_.size() - 2;
  const double f = u - static_cast<double>(k);
  const Row& a = rows_[k];
  const Row& b = rows_[k + 1];
  Row r{};
  auto mix = [f](double x0, double x1) { return x0 + f * (x1 - x0); };
  r.y = y_m;
  r.roll = mix(a.roll, b.roll);
  r.z = mix(a.z, b.z);
  for (int w = 0; w < 2; ++w) {
    r.r[w] = mix(a.r[w], b.r[w]);
    r.delta[w] = mix(a.delta[w], b.delta[w]);
    r.Y[w] = mix(a.Y[w], b.Y[w]);
    r.Z[w] = mix(a.Z[w], b.Z[w]);
    r.B[w] = mix(a.B[w], b.B[w]);
    r.rf[w] = mix(a.rf[w], b.rf[w]);
    r.deltaf[w] = mix(a.deltaf[w], b.deltaf[w]);
    r.Yf[w] = mix(a.Yf[w], b.Yf[w]);
    r.Zf[w] = mix(a.Zf[w], b.Zf[w]);
    r.gapf[w] = mix(a.gapf[w], b.gapf[w]);
    r.Bf[w] = mix(a.Bf[w], b.Bf[w]);
  }
  return r;
}

void WheelRailContact::constraint(double y_m, double& dz_m, double& roll_rad, double& dz_dy,
                                  double& droll_dy) const {
  const Row r = row_at(y_m);
  dz_m = r.z - z0_m_;
  roll_rad = r.roll;
  const double dy = rows_[1].y - rows_[0].y;
  const Row a = row_at(y_m - 0.5 * dy), b = row_at(y_m + 0.5 * dy);
  dz_dy = (b.z - a.z) / dy;
  droll_dy = (b.roll - a.roll) / dy;
}

namespace {

/// What the creep force of every contact point of one wheelset shares in solve().
struct PointLaw {
  const Vehicle3dParams& p;
  const ContactParams& law;
  const AdhesionZone& zone;
  double v_den;    ///< creepage denominator max(|v_w|, v_reg) [m/s]
  double mu_zone;  ///< the zone's friction coefficient (energy: mu_d) [-]
  double k_hyst;   ///< hysteretic zone: the adhesion factor at the lagged creepage, else 1 [-]
};

/// Creep force of one contact point (Hertz ellipse from N and the curvatures A, B; Polach
/// with Kalker's c11, c22; the zone's adhesion model); xi_x, xi_y its creepages.
void point_creep(const PointLaw& pl, double N, double A, double Braw, double xi_x, double xi_y, double& Fx,
                 double& Fy, double& mu, double& K) {
  const Vehicle3dParams& P = pl.p;
  const double nu = P.poisson_ratio;
  const double xi = std::hypot(xi_x, xi_y);
  Fx = Fy = K = 0.0;
  mu = pl.mu_zone * pl.k_hyst;
  if (N <= 0.0 || xi == 0.0) return;
  const double B = std::max(Braw, 0.2 * A);
  const double c = std::cbrt(3.0 * N * (1.0 - nu * nu) / (4.0 * P.young_modulus_Pa * std::sqrt(A * B)));
  const double g = std::pow(B / A, 2.0 / 3.0);  // a/b
  const double a = c * std::sqrt(g), b = c / std::sqrt(g);
  const double cx = P.kalker_c11 * xi_x / xi, cy = P.kalker_c22 * xi_y / xi;
  ContactParams cp = pl.law;
  cp.creep_stiffness_N = 0.375 * M_PI * P.shear_modulus_Pa * std::hypot(cx, cy) * a * b;  // C pi a^2 b
  K = cp.creep_stiffness_N;
  const PolachContact pc(cp);
  const double slip_mps = xi * pl.v_den;
  CreepForce f;
  if (pl.zone.model == AdhesionModel::kEnergy) {
    f = energy_creep_force(pc, xi, slip_mps, N, pl.zone.mu_d, pl.zone.mu_r).force;
  } else if (pl.zone.model == AdhesionModel::kHysteretic) {  // saturated Kalker (no fall with slip velocity) x K
    f = pc.evaluate(xi, 0.0, N, pl.zone.mu);
    f.force_N *= pl.k_hyst;
    f.mu *= pl.k_hyst;
  } else {
    f = pc.evaluate(xi, slip_mps, N, pl.zone.mu);
  }
  mu = f.mu;
  Fx = f.force_N * xi_x / xi;
  Fy = f.force_N * xi_y / xi;
}

}  // namespace

WheelsetContactState WheelRailContact::solve(double y_m, double yaw_rad, double vy_mps,
                                             double vyaw_rps, double v_w_mps, double omega_rps,
                                             double kappa_1pm, const AdhesionZone& zone,
                                             double ext_z_N, double ext_mx_Nm, double lagged_creepage) const {
  WheelsetContactState s;
  const Row row = row_at(y_m);
  const double v_den = std::max(std::fabs(v_w_mps), law_.v_reg_mps);
  const double nu = p_.poisson_ratio;
  const double e_star = p_.young_modulus_Pa / (2.0 * (1.0 - nu * nu));  // E* of two steel bodies
  const double mu_zone = zone.model == AdhesionModel::kEnergy ? zone.mu_d : zone.mu;
  const double k_hyst = zone.model == AdhesionModel::kHysteretic ? hysteretic_adhesion_factor(zone, lagged_creepage) : 1.0;
  const PointLaw pl{p_, law_, zone, v_den, mu_zone, k_hyst};
  double nY[2], nZ[2], tY[2], tZ[2];
  const double xi_y0 = yaw_rad - vy_mps / v_den;
  s.creepage_y = xi_y0;
  // Flange points: elastic Hertz contact, N = 4/3 E* sqrt(R_e) d^1.5 with d the normal approach
  // (the vertical penetration of the tread-borne rigid wheelset times cos(delta_f)) and R_e the
  // equivalent radius 1/(2 sqrt(A B)), A = cos(delta_f) / (2 r_f) (the rolling circle's normal
  // curvature in the inclined contact plane).
  double fFY[2] = {0, 0}, fFZ[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    const double side = w == 0 ? 1.0 : -1.0;
    const double sd = std::sin(row.deltaf[w]), cd = std::cos(row.deltaf[w]);
    const double d = -row.gapf[w] * cd;
    s.flange_angle_rad[w] = row.deltaf[w];
    s.flange_radius_m[w] = row.rf[w];
    if (d <= 0.0) continue;
    const double A = 0.5 * cd / row.rf[w];
    const double B = std::max(row.Bf[w], 0.2 * A);
    const double N = (4.0 / 3.0) * e_star * std::sqrt(1.0 / (2.0 * std::sqrt(A * B))) * d * std::sqrt(d);
    const double e = row.Yf[w];
    const double xi_x = (omega_rps * row.rf[w] - v_w_mps * (1.0 - kappa_1pm * e) + e * vyaw_rps) / v_den;
    double Fx, Fy, mu, K;
    point_creep(pl, N, A, B, xi_x, xi_y0 * cd, Fx, Fy, mu, K);
    s.flange_penetration_m[w] = d;
    s.flange_creepage_x[w] = xi_x;
    s.flange_normal_N[w] = N;
    s.flange_creep_x_N[w] = Fx;
    s.flange_creep_y_N[w] = Fy;
    fFY[w] = -side * sd * N + cd * Fy;
    fFZ[w] = cd * N + side * sd * Fy;
  }
  const double flange_Z = fFZ[0] + fFZ[1];
  const double flange_Mx = row.Yf[0] * fFZ[0] - row.Zf[0] * fFY[0] + row.Yf[1] * fFZ[1] - row.Zf[1] * fFY[1];
  for (int w = 0; w < 2; ++w) {
    const double sd = std::sin(row.delta[w]), cd = std::cos(row.delta[w]);
    const double side = w == 0 ? 1.0 : -1.0;  // left: normal leans to -Y
    nY[w] = -side * sd;
    nZ[w] = cd;
    tY[w] = cd;
    tZ[w] = side * sd;
    s.rolling_radius_m[w] = row.r[w];
    s.contact_angle_rad[w] = row.delta[w];
    s.point_Y_m[w] = row.Y[w];
    s.point_Z_m[w] = row.Z[w];
    const double e = row.Y[w];
    s.creepage_x[w] = (omega_rps * row.r[w] - v_w_mps * (1.0 - kappa_1pm * e) + e * vyaw_rps) / v_den;
    s.creepage_abs[w] = std::hypot(s.creepage_x[w], xi_y0 / cd);
  }
  double T[2] = {0, 0};
  for (int it = 0; it < 3; ++it) {
    // Tread normal forces from the vertical and roll balance with the current tangential
    // forces and the flange forces.
    const double a11 = nZ[0], a12 = nZ[1];
    const double a21 = row.Y[0] * nZ[0] - row.Z[0] * nY[0];
    const double a22 = row.Y[1] * nZ[1] - row.Z[1] * nY[1];
    const double b1 = -ext_z_N - flange_Z - (T[0] * tZ[0] + T[1] * tZ[1]);
    const double b2 = -ext_mx_Nm - flange_Mx - (T[0] * (row.Y[0] * tZ[0] - row.Z[0] * tY[0]) +
                                                T[1] * (row.Y[1] * tZ[1] - row.Z[1] * tY[1]));
    const double det = a11 * a22 - a12 * a21;
    s.normal_N[0] = std::max(0.0, (b1 * a22 - a12 * b2) / det);
    s.normal_N[1] = std::max(0.0, (a11 * b2 - a21 * b1) / det);
    for (int w = 0; w < 2; ++w) {
      const double A = 0.5 / row.r[w];
      point_creep(pl, s.normal_N[w], A, row.B[w], s.creepage_x[w], xi_y0 / std::cos(row.delta[w]), s.creep_x_N[w],
                  s.creep_y_N[w], s.mu[w], s.creep_stiffness_N[w]);
      T[w] = s.creep_y_N[w];
    }
  }
  s.force_track_N[0] = s.creep_x_N[0] + s.creep_x_N[1] + s.flange_creep_x_N[0] + s.flange_creep_x_N[1];
  s.force_track_N[1] = s.force_track_N[2] = 0.0;
  s.moment_x_Nm = s.moment_z_Nm = 0.0;
  for (int w = 0; w < 2; ++w) {
    const double FY = s.normal_N[w] * nY[w] + s.creep_y_N[w] * tY[w];
    const double FZ = s.normal_N[w] * nZ[w] + s.creep_y_N[w] * tZ[w];
    s.force_track_N[1] += FY + fFY[w];
    s.force_track_N[2] += FZ + fFZ[w];
    s.vertical_load_N[w] = FZ + fFZ[w];
    s.lateral_force_N[w] = FY + fFY[w];
    s.moment_x_Nm += row.Y[w] * FZ - row.Z[w] * FY + row.Yf[w] * fFZ[w] - row.Zf[w] * fFY[w];
    s.moment_z_Nm += -row.Y[w] * s.creep_x_N[w] - row.Yf[w] * s.flange_creep_x_N[w];
  }
  // The creep forces are in the wheelset's axes (their creepages are: x the wheel's rolling
  // direction, yawed by psi against the track; the wheel's rotation takes their x parts): in
  // the track frame the lateral creep force of a yawed wheelset has the longitudinal component
  // -psi F_y, the part of the curving resistance that the angle of attack makes, and the
  // longitudinal one the lateral component +psi F_x (issue #19). The normal forces are the
  // rails' (a prismatic rail's normal has no component along the track): not turned.
  double creep_lat = 0.0;
  for (int w = 0; w < 2; ++w)
    creep_lat += s.creep_y_N[w] * tY[w] + std::cos(row.deltaf[w]) * s.flange_creep_y_N[w];
  const double creep_lon = s.force_track_N[0];
  s.force_track_N[0] = creep_lon - yaw_rad * creep_lat;
  s.force_track_N[1] += yaw_rad * creep_lon;
  return s;
}

// ---------------------------------------------------------------------------------------
// Vehicle

Vehicle3dModel::Vehicle3dModel(const VehicleParams& vehicle, const TrainParams& train,
                               const Track& zones, const TrackGeometry& geometry,
                               const Vehicle3dParams& p, const Vehicle3dSwitches& sw,
                               const double imu_lever_arm_m[3])
    : DrivetrainVehicleModel(vehicle, train, DrivetrainLayout{kWheelset0 + kPhi, kStatesPerWheelset},
                             kWheelsets),
      zones_(zones),
      geo_(geometry),
      p_(p),
      sw_(sw) {
  const VehicleParams& veh = drive_.vehicle();
  if (veh.wheelsets.size() != static_cast<std::size_t>(kWheelsets))
    throw std::invalid_argument("vehicle.wheelsets: the full3d model needs 4 wheelsets (Bo-Bo), got " +
                                std::to_string(veh.wheelsets.size()));
  m_bogie_kg_ = 0.5 * (veh.mass_kg - p_.carbody_mass_kg - kWheelsets * p_.wheelset_mass_kg);
  if (!(m_bogie_kg_ > 0.0))
    throw std::invalid_argument("vehicle.mass_kg: must exceed the carbody and wheelset masses of the full3d model");
  // Static load per wheel: the vehicle's weight on its 8 wheels (the trailing train's rests on
  // its own wheels).
  contact_ = std::make_unique<const WheelRailContact>(p_, veh.contact, drive_.radius_m(0),
                                                      veh.mass_kg * kGravity_mps2 / 8.0);
  for (const AdhesionZone& z : zones_.adhesion_zones())
    if (z.model == AdhesionModel::kHysteretic) hysteresis_ = true;
  if (imu_lever_arm_m != nullptr)
    for (int i = 0; i < 3; ++i) lever_arm_m_[i] = imu_lever_arm_m[i];
}

void Vehicle3dModel::initial_state(double v0_mps, const DriverCommand& cmd, double* y) const {
  for (int i = 0; i < state_size(); ++i) y[i] = 0.0;
  y[2] = v0_mps;
  drive_.initial_state(cmd, y);  // the traction torque from zero through its lag (drivetrain.cpp)
  const double r = contact_->table().centred_rolling_radius_m();
  for (int i = 0; i < kWheelsets; ++i) y[index(i, kOmega)] = v0_mps / r;
}

/// The stations and bodies of one evaluation: 0 carbody, 1..2 bogies, 3..6 wheelsets; the
/// forces accumulate in body[].Q in the order of evaluate()'s steps.
struct Vehicle3dModel::Bodies {
  double s = 0.0, v = 0.0;                ///< reference position and speed
  double bogie_X[2] = {0.0, 0.0};         ///< bogie stations from the reference, +-L
  Station st[7];
  Body body[7];
  double y_rel[kWheelsets] = {0, 0, 0, 0};   ///< wheelset lateral shift relative to the irregular rails
  double vy_rel[kWheelsets] = {0, 0, 0, 0};  ///< ... and its rate
  Bodies() = default;
  Bodies(const Bodies&) = delete;  // body[].st points into st
  Bodies& operator=(const Bodies&) = delete;
};

void Vehicle3dModel::evaluate(const double* y, const DriverCommand& cmd, double* ydot, Detail* d) const {
  // Pneumatics and torque lags (the drivetrain's equations).
  drive_.pneumatic_rates(y, cmd, inputs_, ydot);
  Bodies B;
  place_bodies(y, B);
  secondary_suspension_forces(B);
  primary_suspension_forces(B);
  Detail local;
  Detail& D = d != nullptr ? *d : local;
  wheelset_contacts(y, B, ydot, D);
  const double vdot = longitudinal_rates(y, B, ydot);
  body_rates(B, vdot, ydot, D);
}

/// Stations of every body at speed v and the bodies' displacements from the state; the
/// wheelsets' vertical and roll from the contact constraint on the irregular rails.
void Vehicle3dModel::place_bodies(const double* y, Bodies& B) const {
  const Vehicle3dParams& P = p_;
  const double s = y[0], v = y[2];
  B.s = s;
  B.v = v;
  const double L = P.bogie_half_distance_m, a = P.half_wheelbase_m;
  B.bogie_X[0] = L;
  B.bogie_X[1] = -L;
  const double* bogie_X = B.bogie_X;
  Station* st = B.st;
  Body* body = B.body;
  double* y_rel = B.y_rel;
  double* vy_rel = B.vy_rel;
  st[0] = station(geo_, s, v);
  for (int j = 0; j < 2; ++j) st[1 + j] = station(geo_, s + bogie_X[j], v);
  for (int i = 0; i < kWheelsets; ++i)
    st[3 + i] = station(geo_, s + bogie_X[i / 2] + (i % 2 == 0 ? a : -a), v);
  for (int b = 0; b < 7; ++b) body[b].st = &st[b];
  for (int k = 0; k < 5; ++k) {
    body[0].q[1 + k] = y[kCarbody + k];
    body[0].qd[1 + k] = y[kCarbody + 5 + k];
  }
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 6; ++k) {
      body[1 + j].q[k] = y[kBogie0 + kStatesPerBogie * j + k];
      body[1 + j].qd[k] = y[kBogie0 + kStatesPerBogie * j + 6 + k];
    }
  double wz_dy[kWheelsets], wroll_dy[kWheelsets];
  // --- Track irregularities (track.hpp RailIrregularity): imposed rail
  // displacements at each wheelset's station. The contact sees the wheelset relative to the
  // displaced rails: lateral y - (alignment - gauge/2) (a gauge deviation moves the right
  // rail only; its change of the contact geometry itself is neglected), height + vertical
  // level, roll + cant/s0; rates by d/dt = v d/ds. All zero without irregularities.
  for (int i = 0; i < kWheelsets; ++i) {
    const RailIrregularity ir = zones_.irregularity(s + bogie_X[i / 2] + (i % 2 == 0 ? a : -a));
    y_rel[i] = y[index(i, kY)] - (ir.lateral_m - 0.5 * ir.gauge_m);
    vy_rel[i] = y[index(i, kVy)] - v * (ir.dlateral - 0.5 * ir.dgauge);
    Body& w = body[3 + i];
    const Body& bg = body[1 + i / 2];
    double dz, roll;
    contact_->constraint(y_rel[i], dz, roll, wz_dy[i], wroll_dy[i]);
    w.q[0] = bg.q[0];
    w.qd[0] = bg.qd[0];
    w.q[1] = y[index(i, kY)];
    w.qd[1] = y[index(i, kVy)];
    w.q[2] = dz + ir.vertical_m;
    w.qd[2] = wz_dy[i] * vy_rel[i] + v * ir.dvertical;
    w.q[3] = roll + ir.cant_m / kRailContactDistance_m;
    w.qd[3] = wroll_dy[i] * vy_rel[i] + v * ir.dcant / kRailContactDistance_m;
    w.q[5] = y[index(i, kYaw)];
    w.qd[5] = y[index(i, kVyaw)];
  }
}

/// Secondary suspension per bogie: air springs, lateral damper and bump stop, anti-roll bar,
/// anti-yaw dampers, traction rod.
void Vehicle3dModel::secondary_suspension_forces(Bodies& B) const {
  const Vehicle3dParams& P = p_;
  const double fs = sw_.secondary_stiffness_factor;
  const double dmp = sw_.dampers ? 1.0 : 0.0;
  const double m_c = P.carbody_mass_kg;
  const double hc = P.carbody_cg_height_m, hb = P.bogie_cg_height_m, hs = P.secondary_height_m;
  double ks[3], cs[3];
  for (int k = 0; k < 3; ++k) {
    ks[k] = P.secondary_k_N_per_m[k] * fs;
    cs[k] = P.secondary_c_Ns_per_m[k] * std::sqrt(fs) * dmp;
  }
  const double pre_s = m_c * kGravity_mps2 / 4.0;
  const double* bogie_X = B.bogie_X;
  const Station* st = B.st;
  Body* body = B.body;
  for (int j = 0; j < 2; ++j) {
    Body& c = body[0];
    Body& b = body[1 + j];
    const double X = bogie_X[j];
    for (int side = 0; side < 2; ++side) {  // air springs
      const double Y = side == 0 ? P.secondary_half_spacing_m : -P.secondary_half_spacing_m;
      const double pb[3] = {0.0, Y, hs - hb}, pc[3] = {X, Y, hs - hc};
      spring(b, pb, c, pc, ks, cs, pre_s);
    }
    {  // lateral damper and bump stop
      const double pb[3] = {0.0, 0.0, hs - hb}, pc[3] = {X, 0.0, hs - hc};
      double db[3], vb[3], dc[3], vc[3];
      point_motion(b, pb, db, vb);
      point_motion(c, pc, dc, vc);
      const double dy = dc[1] - db[1], vy = vc[1] - vb[1];
      double F = -P.secondary_lateral_damper_Ns_per_m * std::sqrt(fs) * dmp * vy;
      const double clr = P.bump_stop_clearance_m;
      if (dy > clr) F -= P.bump_stop_k_N_per_m * fs * (dy - clr);
      if (dy < -clr) F -= P.bump_stop_k_N_per_m * fs * (dy + clr);
      const double Fc[3] = {0, F, 0}, Fb[3] = {0, -F, 0};
      apply_force(c, pc, Fc);
      apply_force(b, pb, Fb);
    }
    {  // anti-roll bar: roll of the carbody relative to the bogie, in the bogie's frame
      const double rel = (c.q[3] - st[0].dphi * X) - b.q[3];
      const double M = -P.anti_roll_bar_Nm_per_rad * fs * rel;
      c.Q[3] += M;
      b.Q[3] -= M;
    }
    for (int side = 0; side < 2; ++side) {  // anti-yaw dampers (longitudinal, with blow-off)
      const double Y = side == 0 ? P.yaw_damper_half_spacing_m : -P.yaw_damper_half_spacing_m;
      const double pb[3] = {0.0, Y, hs - hb}, pc[3] = {X, Y, hs - hc};
      double db[3], vb[3], dc[3], vc[3];
      point_motion(b, pb, db, vb);
      point_motion(c, pc, dc, vc);
      const double fb = P.yaw_damper_blow_off_N * std::sqrt(fs);
      const double F = dmp * -fb * std::tanh(P.yaw_damper_Ns_per_m * std::sqrt(fs) * (vc[0] - vb[0]) / fb);
      const double Fc[3] = {F, 0, 0}, Fb[3] = {-F, 0, 0};
      apply_force(c, pc, Fc);
      apply_force(b, pb, Fb);
    }
    {  // traction rod (longitudinal)
      const double h = P.traction_rod_height_m;
      const double pb[3] = {0.0, 0.0, h - hb}, pc[3] = {X, 0.0, h - hc};
      const double k[3] = {P.traction_rod_k_N_per_m * fs, 0, 0};
      const double cc[3] = {P.traction_rod_c_Ns_per_m * std::sqrt(fs) * dmp, 0, 0};
      spring(b, pb, c, pc, k, cc, 0.0);
    }
  }
}

/// Primary suspension per axlebox.
void Vehicle3dModel::primary_suspension_forces(Bodies& B) const {
  const Vehicle3dParams& P = p_;
  const double fp = sw_.primary_stiffness_factor;
  const double dmp = sw_.dampers ? 1.0 : 0.0;
  const double m_c = P.carbody_mass_kg, m_b = m_bogie_kg_;
  const double hb = P.bogie_cg_height_m;
  const double a = P.half_wheelbase_m;
  const double r0 = drive_.radius_m(0);
  double kp[3], cp[3];
  for (int k = 0; k < 3; ++k) {
    kp[k] = P.primary_k_N_per_m[k] * fp;
    cp[k] = P.primary_c_Ns_per_m[k] * std::sqrt(fp) * dmp;
  }
  const double pre_p = (m_c + 2.0 * m_b) * kGravity_mps2 / 8.0;
  Body* body = B.body;
  // Primary: the wheelset moves with its bogie longitudinally, so the x forces only give
  // moments (yaw, pitch); remove the x component from the bogie's translation afterwards.
  double bogie_Qx_before[2] = {body[1].Q[0], body[2].Q[0]};
  for (int i = 0; i < kWheelsets; ++i) {
    Body& b = body[1 + i / 2];
    Body& w = body[3 + i];
    const double X = i % 2 == 0 ? a : -a;
    for (int side = 0; side < 2; ++side) {
      const double Y = side == 0 ? P.primary_half_spacing_m : -P.primary_half_spacing_m;
      const double pw[3] = {0.0, Y, 0.0}, pb[3] = {X, Y, r0 - hb};
      spring(w, pw, b, pb, kp, cp, pre_p);
    }
  }
  for (int j = 0; j < 2; ++j) body[1 + j].Q[0] = bogie_Qx_before[j];
}

/// Contact, wheelset rotation, wheelset lateral and yaw rates of the positions; the
/// wheelsets' longitudinal creep forces on their bogies.
void Vehicle3dModel::wheelset_contacts(const double* y, Bodies& B, double* ydot, Detail& D) const {
  const Vehicle3dParams& P = p_;
  const double s = B.s, v = B.v;
  const double a = P.half_wheelbase_m;
  const double m_w = P.wheelset_mass_kg;
  const double hb = P.bogie_cg_height_m;
  const double r0 = drive_.radius_m(0);
  const double* bogie_X = B.bogie_X;
  const Station* st = B.st;
  Body* body = B.body;
  const double* y_rel = B.y_rel;
  const double* vy_rel = B.vy_rel;
  const bool held = latched_;
  for (int i = 0; i < kWheelsets; ++i) {
    Body& w = body[3 + i];
    const Station& sw = st[3 + i];
    const AdhesionZone& zone = zones_.adhesion(s + bogie_X[i / 2] + (i % 2 == 0 ? a : -a));
    const double v_w = v + w.qd[0];
    const double ext_z = w.Q[2] + m_w * (sw.g[2] - sw.a[2]);
    const double ext_mx = w.Q[3];
    // y_rel, vy_rel: relative to the irregular rails (see above).
    const double xi_h = hysteresis_ ? y[hysteresis_index(i)] : 0.0;
    WheelsetContactState cs_ = contact_->solve(y_rel[i], w.q[5], vy_rel[i], w.qd[5], v_w, y[index(i, kOmega)],
                                               sw.kappa, zone, ext_z, ext_mx, xi_h);
    if (hysteresis_)  // the law's lagged creepage follows the wheelset's mean tread creepage
      ydot[hysteresis_index(i)] =
          held ? 0.0 : hysteretic_creepage_rate(zone, 0.5 * (cs_.creepage_abs[0] + cs_.creepage_abs[1]), xi_h);
    if (held) {  // latched: static, no creep forces
      for (int side = 0; side < 2; ++side)
        cs_.creep_x_N[side] = cs_.creep_y_N[side] = cs_.flange_creep_x_N[side] = cs_.flange_creep_y_N[side] = 0.0;
      cs_.force_track_N[0] = 0.0;
      cs_.moment_z_Nm = 0.0;
    }
    D.contact[i] = cs_;
    const double omega = y[index(i, kOmega)];
    const double r_mean = 0.5 * (cs_.rolling_radius_m[0] + cs_.rolling_radius_m[1]);
    const double Tb = held ? 0.0 : drive_.applied_brake_torque_Nm(y[index(i, kCylinder)], omega * r_mean, false);
    const double creep_torque = cs_.creep_x_N[0] * cs_.rolling_radius_m[0] + cs_.creep_x_N[1] * cs_.rolling_radius_m[1] +
                                cs_.flange_creep_x_N[0] * cs_.flange_radius_m[0] + cs_.flange_creep_x_N[1] * cs_.flange_radius_m[1];
    if (held) {
      ydot[index(i, kPhi)] = ydot[index(i, kOmega)] = 0.0;
      ydot[index(i, kY)] = ydot[index(i, kYaw)] = ydot[index(i, kVy)] = ydot[index(i, kVyaw)] = 0.0;
      continue;
    }
    ydot[index(i, kPhi)] = omega;
    ydot[index(i, kOmega)] = drive_.axle_acceleration_rps2(y, i, inputs_, Tb, creep_torque);
    ydot[index(i, kY)] = w.qd[1];
    ydot[index(i, kYaw)] = w.qd[5];
    // Bogie receives the wheelset's longitudinal creep force at the axle centre.
    const double pax[3] = {i % 2 == 0 ? a : -a, 0.0, r0 - hb};
    const double Fx[3] = {cs_.force_track_N[0], 0.0, 0.0};
    apply_force(body[1 + i / 2], pax, Fx);
    (void)sw;
  }
}

/// Longitudinal: carbody and trailing train (ydot of s, path, v); the rear coupler's pitch
/// moment on the carbody. Returns v'.
double Vehicle3dModel::longitudinal_rates(const double* y, Bodies& B, double* ydot) const {
  const Vehicle3dParams& P = p_;
  const double v = B.v;
  const double m_c = P.carbody_mass_kg;
  const double hc = P.carbody_cg_height_m;
  const Station* st = B.st;
  Body* body = B.body;
  const bool held = latched_;
  const double m_tr = drive_.train().trailing_mass_kg;
  const double trailing_brake_N = drive_.trailing_brake_N(y[3], v);
  const double R_tr = drive_.trailing_resistance_N(v);
  const double m_ct = m_c + m_tr;
  double vdot = (body[0].Q[0] - drive_.vehicle_resistance_N(v) - R_tr - trailing_brake_N + m_ct * st[0].g[0]) / m_ct;
  if (held) vdot = 0.0;
  {  // rear coupler force of the trailing train on the carbody
    const double Fcp = -(m_tr * (vdot - st[0].g[0]) + R_tr + trailing_brake_N);
    const double pcp[3] = {-P.coupler_half_length_m, 0.0, P.coupler_height_m - hc};
    const double F[3] = {held ? 0.0 : Fcp, 0.0, 0.0};
    const double Qx = body[0].Q[0];
    apply_force(body[0], pcp, F);
    body[0].Q[0] = Qx;  // already in the reference equation
  }
  ydot[0] = held ? 0.0 : v;
  ydot[1] = held ? 0.0 : std::fabs(v);
  ydot[2] = vdot;
  return vdot;
}

/// Accelerations of the carbody, the bogies (with their wheelsets in x) and the wheelsets'
/// lateral and yaw motion.
void Vehicle3dModel::body_rates(const Bodies& B, double vdot, double* ydot, Detail& D) const {
  const Vehicle3dParams& P = p_;
  const double v = B.v;
  const double m_c = P.carbody_mass_kg, m_b = m_bogie_kg_, m_w = P.wheelset_mass_kg;
  const Station* st = B.st;
  const Body* body = B.body;
  const bool held = latched_;
  // Carbody.
  {
    const Body& c = body[0];
    const Station& S = st[0];
    const double* I = P.carbody_inertia_kgm2;
    double qdd[5];
    qdd[0] = c.Q[1] / m_c - S.a[1] + S.g[1];
    qdd[1] = c.Q[2] / m_c - S.a[2] + S.g[2];
    qdd[2] = c.Q[3] / I[0] - vdot * S.dphi;
    qdd[3] = c.Q[4] / I[1] - vdot * S.dtheta;
    qdd[4] = c.Q[5] / I[2] - vdot * S.kappa - v * v * S.dkappa;
    for (int k = 0; k < 5; ++k) {
      ydot[kCarbody + k] = held ? 0.0 : c.qd[1 + k];
      ydot[kCarbody + 5 + k] = held ? 0.0 : qdd[k];
      D.carbody_qdd[k] = held ? 0.0 : qdd[k];
    }
    D.accel_track_mps2[0] = vdot;
    D.accel_track_mps2[1] = held ? 0.0 : S.a[1] + qdd[0];
    D.accel_track_mps2[2] = held ? 0.0 : S.a[2] + qdd[1];
    for (int k = 0; k < 3; ++k) D.gravity_track_mps2[k] = S.g[k];
  }
  // Bogies (with their wheelsets in x).
  for (int j = 0; j < 2; ++j) {
    const Body& b = body[1 + j];
    const Station& S = st[1 + j];
    const double* I = P.bogie_inertia_kgm2;
    const double m_x = m_b + 2.0 * m_w;
    double qdd[6];
    qdd[0] = b.Q[0] / m_x - vdot + S.g[0];
    qdd[1] = b.Q[1] / m_b - S.a[1] + S.g[1];
    qdd[2] = b.Q[2] / m_b - S.a[2] + S.g[2];
    qdd[3] = b.Q[3] / I[0] - vdot * S.dphi;
    qdd[4] = b.Q[4] / I[1] - vdot * S.dtheta;
    qdd[5] = b.Q[5] / I[2] - vdot * S.kappa - v * v * S.dkappa;
    for (int k = 0; k < 6; ++k) {
      ydot[kBogie0 + kStatesPerBogie * j + k] = held ? 0.0 : b.qd[k];
      ydot[kBogie0 + kStatesPerBogie * j + 6 + k] = held ? 0.0 : qdd[k];
    }
  }
  // Wheelsets lateral and yaw.
  if (!held)
    for (int i = 0; i < kWheelsets; ++i) {
      const Body& w = body[3 + i];
      const Station& S = st[3 + i];
      const WheelsetContactState& cs_ = D.contact[i];
      ydot[index(i, kVy)] = (w.Q[1] + cs_.force_track_N[1]) / m_w - S.a[1] + S.g[1];
      ydot[index(i, kVyaw)] = (w.Q[5] + cs_.moment_z_Nm) / P.wheelset_inertia_kgm2[1] - vdot * S.kappa - v * v * S.dkappa;
    }
}

void Vehicle3dModel::derivatives(double /*t_s*/, const double* y, const DriverCommand& cmd, double* ydot) const {
  evaluate(y, cmd, ydot, nullptr);
}

void Vehicle3dModel::outputs(double /*t_s*/, const double* y, const DriverCommand& cmd, ModelOutputs& out) const {
  double ydot[kBaseStates + kWheelsets];
  Detail D;
  evaluate(y, cmd, ydot, &D);
  const double s = y[0], v = y[2];
  out.s_m = s;
  out.path_m = y[1];
  // Latched: at rest by definition (ydot of s, path, wheel angles is 0). The speed states keep
  // what the solver's modified Newton leaves in them after latch() zeroed them (~1e-9 m/s with
  // a Jacobian from before the latch); the truth reports the latched vehicle's 0.
  out.v_mps = latched_ ? 0.0 : v;
  out.a_mps2 = ydot[2];
  // Carbody attitude: track frame + relative (small) angles.
  const double* qc = &y[kCarbody];      // y, z, phi, theta, psi
  const double* qcd = &y[kCarbody + 5];
  const TrackPoint tp = geo_.at(s);
  out.attitude_rad[0] = tp.cant_rad + qc[2];
  out.attitude_rad[1] = tp.gradient_rad + qc[3];
  out.attitude_rad[2] = tp.heading_rad + qc[4];
  // Angular velocity in the carbody frame (rotation vector rates; nose-up pitch is -y).
  const double w[3] = {v * tp.darboux_radpm.x() + qcd[2], v * tp.darboux_radpm.y() - qcd[3],
                       v * tp.darboux_radpm.z() + qcd[4]};
  const double al[3] = {D.carbody_qdd[2], -D.carbody_qdd[3], D.carbody_qdd[4]};
  const double* r = lever_arm_m_;
  double wr[3] = {w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]};
  double f[3];
  for (int k = 0; k < 3; ++k) f[k] = D.accel_track_mps2[k] - D.gravity_track_mps2[k];
  f[0] += al[1] * r[2] - al[2] * r[1] + (w[1] * wr[2] - w[2] * wr[1]);
  f[1] += al[2] * r[0] - al[0] * r[2] + (w[2] * wr[0] - w[0] * wr[2]);
  f[2] += al[0] * r[1] - al[1] * r[0] + (w[0] * wr[1] - w[1] * wr[0]);
  // Into the carbody frame: f_b = f - eps x f, eps = (phi, -theta, psi).
  const double e[3] = {qc[2], -qc[3], qc[4]};
  out.specific_force_mps2[0] = f[0] - (e[1] * f[2] - e[2] * f[1]);
  out.specific_force_mps2[1] = f[1] - (e[2] * f[0] - e[0] * f[2]);
  out.specific_force_mps2[2] = f[2] - (e[0] * f[1] - e[1] * f[0]);
  for (int k = 0; k < 3; ++k) out.rate_rps[k] = w[k];
  const std::size_t n = kWheelsets;
  out.wheel_speed_mps.resize(n);
  out.creepage.resize(n);
  out.lateral_m.resize(n);
  out.mu.resize(n);
  out.brake_torque_Nm.resize(n);
  out.traction_torque_Nm.resize(n);
  out.cylinder_pressure_Pa.resize(n);
  out.distributor_pressure_Pa = y[4];
  for (std::size_t k = 0; k < n; ++k) {
    const int i = static_cast<int>(k);
    const WheelsetContactState& c = D.contact[k];
    const double r_mean = 0.5 * (c.rolling_radius_m[0] + c.rolling_radius_m[1]);
    const double omega = y[index(i, kOmega)];
    out.wheel_speed_mps[k] = latched_ ? 0.0 : omega * r_mean;
    out.creepage[k] = latched_ ? 0.0 : 0.5 * (c.creepage_x[0] + c.creepage_x[1]);
    out.lateral_m[k] = y[index(i, kY)];
    out.mu[k] = 0.5 * (c.mu[0] + c.mu[1]);
    out.brake_torque_Nm[k] = drive_.applied_brake_torque_Nm(y[index(i, kCylinder)], omega * r_mean, latched_);
    out.traction_torque_Nm[k] = drive_.motor_torque_Nm(y, i, inputs_);
    out.cylinder_pressure_Pa[k] = y[index(i, kCylinder)];
  }
}

std::vector<double> Vehicle3dModel::abs_tolerances() const {
  std::vector<double> t(static_cast<std::size_t>(state_size()), 1e-8);
  t[0] = t[1] = 1e-7;
  t[2] = 1e-9;
  t[3] = 1e-9;
  t[4] = 1e-3;
  for (int i = 0; i < kWheelsets; ++i) {
    t[static_cast<std::size_t>(index(i, kPhi))] = 1e-9;
    t[static_cast<std::size_t>(index(i, kOmega))] = 1e-8;
    t[static_cast<std::size_t>(index(i, kCylinder))] = 1e-3;
    t[static_cast<std::size_t>(index(i, kTorque))] = 1e-4;
  }
  return t;
}

double Vehicle3dModel::hold_margin_N(const double* y, const DriverCommand& /*cmd*/) const {
  const double gravity_N = -drive_.total_mass_kg() * kGravity_mps2 * std::sin(geo_.gradient_rad(y[0]));
  return drive_.hold_margin_N(y, inputs_, zones_.mu0(y[0]), gravity_N);
}

void Vehicle3dModel::latch(double* y) {
  latched_ = true;
  y[2] = 0.0;
  for (int k = 0; k < 5; ++k) y[kCarbody + 5 + k] = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 6; ++k) y[kBogie0 + kStatesPerBogie * j + 6 + k] = 0.0;
  for (int i = 0; i < kWheelsets; ++i) y[index(i, kOmega)] = y[index(i, kVy)] = y[index(i, kVyaw)] = 0.0;
}

double Vehicle3dModel::resistance_N(double s_m, double v_mps) const {
  return drive_.resistance_N(v_mps, geo_.gradient_rad(s_m));
}

}  // namespace odosil::plant
