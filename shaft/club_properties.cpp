// What a clubmaker measures on the assembled club (shaft.h): mass, balance
// point, swingweight on the 14 in Lorythmic scale, moment of inertia about
// the butt, and the shaft frequency on a 5 in analyser clamp. Computed from
// the shaft's profile (ρA(x) by quadrature), the grip as a uniform tube,
// the butt counterweight as a point mass and the clubhead's mass
// properties, all placed by the undeformed club geometry of RigidClub.
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "shaft/shaft.h"

namespace golfdrive::shaft {
namespace {

using SimTK::Inertia;
using SimTK::Vec3;

// Two-point Gauss–Legendre on `n` panels: exact for the cubic ρA times x².
template <class F>
double integrate(F f, double L, int n = 64) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (double xi : g) sum += 0.5 * (L / n) * f((i + xi) * L / n);
  return sum;
}

}  // namespace

double shaftMass_kg(const ShaftProfile& profile, double length_m) {
  return integrate([&](double x) { return profile.massPerLength(x); }, length_m);
}

ShaftMassMoments shaftMassMoments(const ShaftProfile& s, double L) {
  ShaftMassMoments m;
  m.mass_kg = shaftMass_kg(s, L);
  m.first_kgm = integrate([&](double x) { return s.massPerLength(x) * x; }, L);
  m.second_kgm2 = integrate([&](double x) { return s.massPerLength(x) * x * x; }, L);
  m.section_transverse_kgm2 = integrate([&](double x) { return 0.5 * s.polarInertiaPerLength(x); }, L);
  m.section_polar_kgm2 = integrate([&](double x) { return s.polarInertiaPerLength(x); }, L);
  return m;
}

double installedShaftLength_m(const ClubDescription& d) {
  const RigidClub rigid(d);
  const ClubGeometry g = rigid.geometry();
  const Vec3 p_KTip = g.X_K_H * toSimTK(d.head.p_HShaftTip_InH);
  return g.p_KButt[1] - p_KTip[1];
}

std::string swingweightLabel(double points) {
  const double half = std::round(2.0 * points) / 2.0;
  if (half < 0.0 || half >= 70.0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f points", points);
    return buf;
  }
  const int letter = static_cast<int>(half / 10.0);
  const double digit = half - 10.0 * letter;
  char buf[16];
  if (digit == std::floor(digit))
    std::snprintf(buf, sizeof buf, "%c%d", 'A' + letter, static_cast<int>(digit));
  else
    std::snprintf(buf, sizeof buf, "%c%.1f", 'A' + letter, digit);
  return buf;
}

ClubProperties clubProperties(const ClubDescription& d) {
  const RigidClub rigid(d);  // validates the description
  const ClubGeometry g = rigid.geometry();
  const double butt_y = g.p_KButt[1];
  const double L = installedShaftLength_m(d);
  if (L > d.shaft_profile.length_m + 0.0254)
    throw InputError("club: the installed shaft (" + std::to_string(L) +
                     " m) is longer than the shaft profile (" + std::to_string(d.shaft_profile.length_m) +
                     " m)");
  const ShaftProfile& s = d.shaft_profile;
  ClubProperties p;
  p.installed_shaft_length_m = L;

  // Everything as (mass, first moment, inertia about the butt) in K.
  double m = 0.0;
  Vec3 first(0);
  Inertia I_butt(0.0);
  const auto add = [&](double mass, const Vec3& p_KCg, const Inertia& I_cg) {
    const Vec3 p_ButtCg = p_KCg - g.p_KButt;
    m += mass;
    first += mass * p_KCg;
    I_butt += I_cg.shiftFromMassCenter(-p_ButtCg, mass);
  };
  // Shaft: slices of the continuous profile (the tube's own section inertia
  // ρA r²/2 about transverse axes is kept; it is < 0.1 % of the total).
  const ShaftMassMoments mm = shaftMassMoments(s, L);
  p.shaft_mass_kg = mm.mass_kg;
  const double s1 = mm.first_kgm, s2 = mm.second_kgm2, ring = mm.section_transverse_kgm2,
               polar = mm.section_polar_kgm2;
  {
    const double x_cg = s1 / p.shaft_mass_kg;
    const double transverse = s2 - p.shaft_mass_kg * x_cg * x_cg + ring;
    add(p.shaft_mass_kg, Vec3(0, butt_y - x_cg, 0), Inertia(transverse, polar, transverse));
  }
  // Grip: a uniform thin tube over grip_length from the butt.
  {
    const double r = 0.5 * d.shaft_butt_diameter_m, lg = d.grip_length_m;
    const double transverse = d.grip_mass_kg * (lg * lg / 12.0 + r * r / 2.0);
    add(d.grip_mass_kg, Vec3(0, butt_y - 0.5 * lg, 0), Inertia(transverse, d.grip_mass_kg * r * r, transverse));
  }
  add(d.butt_counterweight_kg, g.p_KButt, Inertia(0.0));
  // Head: CG and central inertia from H.
  {
    const auto& J = d.head.inertia_about_cg_InH;
    const Inertia I_H(J.xx, J.yy, J.zz, J.xy, J.xz, J.yz);
    add(d.head.mass_kg, g.X_K_H * toSimTK(d.head.p_HCg_InH), I_H.reexpress(~g.X_K_H.R()));
  }
  p.total_mass_kg = m;
  // Balance point: the CG's distance from the butt along the shaft axis
  // (the club lies horizontal, shaft axis on the scale; off-axis offsets of
  // the head's CG do not change the moment about the fulcrum).
  p.balance_point_from_butt_m = butt_y - first[1] / m;
  // Swingweight: the club's weight moment about the fulcrum 14 in from the
  // butt, in inch-ounces (Maltby's method, as Tutelman "Measuring
  // swingweight" describes it).
  p.swingweight_inoz = units::kgToOz(m) * units::mToIn(p.balance_point_from_butt_m - kSwingweightFulcrum_m);
  p.swingweight_points = 30.0 + (p.swingweight_inoz - kSwingweightD0_inoz) / kSwingweightInozPerPoint;
  p.moi_about_butt_kgm2 = I_butt.getMoments()[2];

  // Frequency analyser: the butt clamped over 5 in, the head on, the first
  // bending mode in the lead plane of the FE reference.
  ShaftProfile installed = s;
  installed.length_m = L;
  const BeamModes modes = feModes(installed, tipBodyFromClubhead(d.head), Clamp{kAnalyserClampLength_m}, 60);
  p.analyser_cpm = cyclesPerMinute(modes.lead_lag_hz.front());
  return p;
}

}  // namespace golfdrive::shaft
