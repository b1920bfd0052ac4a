// The swing feasibility monitor of thesis Sec. 3.5.3: range of motion (item
// 1), segment intersection (item 2), clubhead ground penetration with the 5 %
// hip-height allowance (item 3) and the face centre's distance from the ball
// window after the downswing starts (item 4). observe() runs after every
// integrator step; all its storage is sized in the constructor.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "golfer/segment_geometry.h"

namespace golfdrive::golfer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double clampTo(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

void validateWindow(const BallWindow& w) {
  if (!(w.forward_m >= 0.0 && w.forward_m < 10.0 && w.half_width_z_m >= 0.0 &&
        w.half_width_z_m < 10.0 && std::isfinite(w.ball_centre_height_m) &&
        isFinite(w.p_GFaceAtAddress_m)))
    throw InputError("ball window: forward_m and half_width_z_m must be in [0, 10) m, "
                     "the address face centre and ball height finite");
}

}  // namespace

// ---------------------------------------------------------------- range of motion

std::array<std::pair<double, double>, kNumCoords> rangeOfMotion() {
  // Passive biomechanical range of motion in jointTable()'s conventions
  // (signs and zeros). AAOS = American Academy of Orthopaedic Surgeons
  // (1965) normal values as tabulated by Norkin & White, Measurement of Joint
  // Motion, Table A.1; Boone & Azen (1979), men 18-54 y, same table. Reasons
  // in docs/golfer.md "Feasibility".
  const double deg = SimTK::Pi / 180.0;
  std::array<std::pair<double, double>, kNumCoords> r{};
  // Pelvis slider: the pelvis stays between the feet (ankles 0.13 H either
  // side of the origin), five times the measured 51 +- 35 mm shift.
  r[kPelvisX] = {-0.25, 0.25};
  // Pelvis turn on planted feet: trail-hip medial / lead-hip lateral rotation
  // (about 45 deg each, hip ROM) plus foot and knee give; tour players turn
  // 45-55 deg at the top (McTeigue et al. 1994) and face the target at the
  // finish with the trail foot pivoting.
  r[kPelvisRotation] = {-75 * deg, 100 * deg};
  // Thoracolumbar axial rotation over the pelvis: 45 deg (AAOS); golfers'
  // X-factor about 47 deg at the top plus 5 deg of stretch (Cheetham et al.
  // 2001), the longest hitters near 60.
  r[kTorsoRotation] = {-60 * deg, 60 * deg};
  // Consistency with the passive torques the model applies (Eq. 3.5, Table
  // 3.2): every limit lies at or beyond its joint's breakpoint, where the
  // passive torque only begins to rise; past the two stiff stops (k >= 10
  // /rad: wrist radial deviation, elbow extension) it lies at least one
  // e-folding length 1/k beyond it, where that torque has risen e-fold.
  //
  // Shoulder: flexion 180 (AAOS); extension 75: AAOS 60 and Boone & Azen 62
  // are glenohumeral-plus-girdle values for the arm at the side, but the
  // model's fixed shoulder centres cannot show scapular tilt and Table 3.2's
  // extension breakpoint is 1.27 rad = 72.8 deg, so the limit sits just past
  // it. Second axis (horizontal add/abduction when the arm is raised):
  // adduction 45 deg past forward (AAOS horizontal adduction 135 from the
  // side) plus 40 deg of scapular protraction the model's fixed shoulder
  // centres cannot show, which also clears Table 3.2's adduction breakpoint
  // (-1.35 rad = 77 deg); abduction to 45 deg behind the frontal plane (135
  // from forward).
  for (int c : {kLeadShoulderFlexExt, kTrailShoulderFlexExt}) r[c] = {-180 * deg, 75 * deg};
  for (int c : {kLeadShoulderAddAbd, kTrailShoulderAddAbd}) r[c] = {-85 * deg, 135 * deg};
  // Forearm: passive pronation 85, supination 90 (Zwerus et al. 2017: active
  // 80 / 87, passive 3-5 more). The lead arm has no elbow and its shoulder
  // no axial rotation, so its pin carries humeral rotation (medial 70,
  // lateral 90, AAOS) in series with the forearm's.
  r[kLeadForearmProSup] = {-180 * deg, 155 * deg};
  r[kTrailForearmProSup] = {-90 * deg, 85 * deg};
  // Wrist deviation: radial 30 deg. AAOS 20 and Boone & Azen 22 are active
  // values and lie inside Table 3.2's radial breakpoint (0.42 rad = 24.1
  // deg), where the model's passive torque has not yet begun to resist;
  // 24.1 deg + 1/k4 (5.5 deg) = 29.6 deg, where it has risen e-fold (2.5
  // N·m; 2.7 N·m at 30 deg, 3 % of Table 3.1's 90 N·m wrist torque). Golf data agree: the lead wrist's radial deviation (the
  // "cock") at the top of elite drives is commonly 20-35 deg. Ulnar 35
  // (Boone & Azen 36; AAOS 30), past the -0.51 rad = -29.2 deg breakpoint.
  // Flexion 80, extension 70 (AAOS), past the +-1.1 rad (64-65 deg)
  // breakpoints.
  r[kLeadWristUlnRad] = r[kTrailWristUlnRad] = {-35 * deg, 30 * deg};
  r[kTrailWristFlexExt] = {-80 * deg, 70 * deg};
  // Elbow: flexion 150 (AAOS), extension to 5 deg past straight (Zwerus et
  // al. 2017: active 2 deg of hyperextension, passive 3-5 more): past Table
  // 3.2's 0.03 rad = 1.7 deg stop by more than 1/k4 = 2.8 deg, where its
  // passive torque is 11.5 N·m (13 % of Table 3.1's 90 N·m elbow torque).
  r[kTrailElbowFlexExt] = {-150 * deg, 5 * deg};
  return r;
}

// ---------------------------------------------------------------- ball window

double BallWindow::distance_m(const Vec3& p) const {
  const double x0 = p_GFaceAtAddress_m.x, z0 = p_GFaceAtAddress_m.z;
  const double dx = clampTo(p.x, x0, x0 + forward_m) - p.x;
  const double dz = clampTo(p.z, z0 - half_width_z_m, z0 + half_width_z_m) - p.z;
  const double dy = ball_centre_height_m - p.y;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool BallWindow::contains_xz(const Vec3& p) const {
  const double x0 = p_GFaceAtAddress_m.x, z0 = p_GFaceAtAddress_m.z;
  return p.x >= x0 && p.x <= x0 + forward_m && std::abs(p.z - z0) <= half_width_z_m;
}

double BallWindow::pathDistance_m(const Vec3& a, const Vec3& b) const {
  // Segment to convex rectangle: zero where the segment pierces it; else the
  // least of the end points' distances and the segment's distances from the
  // four edges.
  const double ya = a.y - ball_centre_height_m, yb = b.y - ball_centre_height_m;
  if (ya * yb <= 0.0 && ya != yb) {
    const double s = ya / (ya - yb);
    if (contains_xz(a + (b - a) * s)) return 0.0;
  }
  double d = std::min(distance_m(a), distance_m(b));
  const double x0 = p_GFaceAtAddress_m.x, x1 = x0 + forward_m;
  const double z0 = p_GFaceAtAddress_m.z - half_width_z_m, z1 = z0 + 2.0 * half_width_z_m;
  const double y = ball_centre_height_m;
  const SimTK::Vec3 c[4] = {{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}};
  const SimTK::Vec3 sa = toSimTK(a), sb = toSimTK(b);
  for (int i = 0; i < 4; ++i) d = std::min(d, segmentDistance(sa, sb, c[i], c[(i + 1) % 4]));
  return d;
}

// ---------------------------------------------------------------- report

bool FeasibilityReport::feasible() const {
  return joints_beyond_rom == 0 && segment_intersections == 0 && !ground_contact;
}

// ---------------------------------------------------------------- monitor

struct FeasibilityMonitor::Impl {
  SegmentGeometry geo;
  std::array<const SimTK::MobilizedBody*, kNumGeomFrames> bodies{};
  std::array<int, kNumCoords> q_index{};
  std::array<std::pair<double, double>, kNumCoords> rom{};  ///< the golfer's (GolferParams)
  BallWindow window;
  double downswing_start_s = 0.0;
  SimTK::Vec3 p_HeadBody_Face{0};
  // Per-step scratch and per-pair history, sized once.
  std::array<SimTK::Transform, kNumGeomFrames> X_GF;
  std::vector<SimTK::Vec3> end_a, end_b;
  std::vector<double> clearance, pair_time;
  std::vector<char> was_in, ever_in;
  double prev_t = 0.0;
  bool have_prev = false;
  SimTK::Vec3 prev_face{0};
  bool prev_face_in_downswing = false;
  bool check_follow_through = false;
  bool went_through_window = false;  ///< the face's path has pierced the window
  /// ... and then passed its forward edge: the checks have stopped.
  bool swingOver() const { return report.checks_ended_s >= 0.0; }
  mutable FeasibilityReport report;

  SimTK::Vec3 point(const CapsuleEnd& e) const {
    const SimTK::Vec3 p = X_GF[e.frame1] * e.p1;
    return e.w == 0.0 ? p : (1.0 - e.w) * p + e.w * (X_GF[e.frame2] * e.p2);
  }
  void observeRom(const SimTK::State& s, double t);
  void observeSegments(double dt);
  void observeGround();
  void observeWindow(double t);
};

void FeasibilityMonitor::Impl::observeRom(const SimTK::State& s, double t) {
  const SimTK::Vector& Q = s.getQ();
  for (int c = 0; c < kNumCoords; ++c) {
    const double q = Q[q_index[c]];
    const double excess = std::max({rom[c].first - q, q - rom[c].second, 0.0});
    if (excess > report.rom_excess[c]) {
      report.rom_excess[c] = excess;
      report.rom_excess_time_s[c] = t;
    }
  }
}

void FeasibilityMonitor::Impl::observeSegments(double dt) {
  const int n = int(geo.capsules.size());
  for (int i = 0; i < n; ++i) {
    end_a[i] = point(geo.capsules[i].a);
    end_b[i] = point(geo.capsules[i].b);
  }
  std::fill(clearance.begin(), clearance.end(), kInf);
  for (const CapsulePair& cp : geo.capsule_pairs) {
    const double d = segmentDistance(end_a[cp.c1], end_b[cp.c1], end_a[cp.c2], end_b[cp.c2]) -
                     geo.capsules[cp.c1].radius_m - geo.capsules[cp.c2].radius_m;
    clearance[cp.pair] = std::min(clearance[cp.pair], d);
  }
  for (int p = 0; p < int(clearance.size()); ++p) {
    const char in = clearance[p] < 0.0;
    // Trapezoid between steps: a pair in contact at both ends counts the
    // whole step, at one end half of it.
    pair_time[p] += 0.5 * dt * (double(in) + double(was_in[p]));
    was_in[p] = in;
    if (in) {
      ever_in[p] = 1;
      report.max_intersection_depth_m = std::max(report.max_intersection_depth_m, -clearance[p]);
    }
  }
}

void FeasibilityMonitor::Impl::observeGround() {
  const SimTK::Transform& X = X_GF[kFrameClubHead];
  for (const SimTK::Vec3& p : geo.p_HeadBody_points)
    report.max_ground_penetration_m = std::max(report.max_ground_penetration_m, -(X * p)[1]);
}

void FeasibilityMonitor::Impl::observeWindow(double t) {
  const SimTK::Vec3 face = X_GF[kFrameClubHead] * p_HeadBody_Face;
  const bool in_downswing = t >= downswing_start_s;
  if (in_downswing) {
    const Vec3 f = toPlain(face);
    const double d = prev_face_in_downswing ? window.pathDistance_m(toPlain(prev_face), f)
                                            : window.distance_m(f);
    if (d < report.min_window_distance_m) {
      report.min_window_distance_m = d;
      report.min_window_distance_time_s = t;
    }
  }
  prev_face = face;
  prev_face_in_downswing = in_downswing;
  // The swing ends at impact: once the face has gone through the window (its
  // path pierced it, so every impact point lies behind) and then past its
  // forward edge. A face that passes that edge elsewhere (high, or wide) has
  // not reached the ball: its swing is checked to the end.
  if (in_downswing && report.min_window_distance_m == 0.0) went_through_window = true;
  if (went_through_window && !check_follow_through && !swingOver() &&
      face[0] > window.p_GFaceAtAddress_m.x + window.forward_m)
    report.checks_ended_s = t;
}

FeasibilityMonitor::FeasibilityMonitor(const GolferSystem& golfer, const BallWindow& window,
                                       double downswing_start_s)
    : FeasibilityMonitor(golfer, window, downswing_start_s, FeasibilityOptions{}) {}

FeasibilityMonitor::FeasibilityMonitor(const GolferSystem& golfer, const BallWindow& window,
                                       double downswing_start_s, const FeasibilityOptions& o)
    : m_impl(std::make_unique<Impl>()) {
  if (!(o.segment_radius_scale > 0.0 && o.segment_radius_scale <= 1.5))
    throw InputError("feasibility segment_radius_scale must be in (0, 1.5], got " +
                     std::to_string(o.segment_radius_scale));
  if (!(o.ground_allowance_fraction >= 0.0 && o.ground_allowance_fraction <= 0.2))
    throw InputError("feasibility ground_allowance_fraction must be in [0, 0.2]");
  validateWindow(window);
  // The public interface gives a const golfer; the monitor only reads it.
  const GolferSystem::Impl& g = SystemInternals::of(golfer);
  Impl& m = *m_impl;
  m.geo = segmentGeometry(g, o);
  m.bodies = geomBodies(g);
  m.q_index = g.q_index;
  m.rom = g.params.range_of_motion;
  m.window = window;
  m.downswing_start_s = downswing_start_s;
  m.check_follow_through = o.check_follow_through;
  m.p_HeadBody_Face = g.club.X_HeadBody_H.p();
  m.end_a.resize(m.geo.capsules.size());
  m.end_b.resize(m.geo.capsules.size());
  const size_t pairs = m.geo.pair_names.size();
  m.clearance.assign(pairs, kInf);
  m.pair_time.assign(pairs, 0.0);
  m.was_in.assign(pairs, 0);
  m.ever_in.assign(pairs, 0);
  m.report.ground_allowance_m = o.ground_allowance_fraction * g.params.body.height_m;
  m.report.intersecting_pairs.reserve(pairs);
  m.report.intersecting_pair_time_s.reserve(pairs);
}

FeasibilityMonitor::~FeasibilityMonitor() = default;
FeasibilityMonitor::FeasibilityMonitor(FeasibilityMonitor&&) noexcept = default;
FeasibilityMonitor& FeasibilityMonitor::operator=(FeasibilityMonitor&&) noexcept = default;

void FeasibilityMonitor::observe(const GolferSystem&, const SimTK::State& state) {
  Impl& m = *m_impl;
  const double t = state.getTime();
  const double dt = m.have_prev ? std::max(0.0, t - m.prev_t) : 0.0;
  for (int i = 0; i < kNumGeomFrames; ++i) m.X_GF[i] = m.bodies[i]->getBodyTransform(state);
  if (!m.swingOver()) {  // the step that ends the swing is still checked
    m.observeRom(state, t);
    m.observeSegments(dt);
    m.observeGround();
  }
  m.observeWindow(t);
  m.prev_t = t;
  m.have_prev = true;
  ++m.report.steps_observed;
}

const FeasibilityReport& FeasibilityMonitor::report() const {
  const Impl& m = *m_impl;
  FeasibilityReport& r = m.report;
  r.joints_beyond_rom = int(std::count_if(r.rom_excess.begin(), r.rom_excess.end(),
                                          [](double e) { return e > 0.0; }));
  r.intersecting_pairs.clear();
  r.intersecting_pair_time_s.clear();
  r.intersection_time_s = 0.0;
  for (size_t p = 0; p < m.geo.pair_names.size(); ++p) {
    if (!m.ever_in[p]) continue;
    r.intersecting_pairs.push_back(m.geo.pair_names[p]);
    r.intersecting_pair_time_s.push_back(m.pair_time[p]);
    r.intersection_time_s += m.pair_time[p];
  }
  r.segment_intersections = int(r.intersecting_pairs.size());
  r.ground_contact = r.max_ground_penetration_m > r.ground_allowance_m;
  return r;
}

void FeasibilityMonitor::reset(const BallWindow& window, double downswing_start_s) {
  validateWindow(window);
  Impl& m = *m_impl;
  const double allowance = m.report.ground_allowance_m;
  m.report = FeasibilityReport{};
  m.report.ground_allowance_m = allowance;
  m.report.intersecting_pairs.reserve(m.geo.pair_names.size());
  m.report.intersecting_pair_time_s.reserve(m.geo.pair_names.size());
  m.window = window;
  m.downswing_start_s = downswing_start_s;
  std::fill(m.clearance.begin(), m.clearance.end(), kInf);
  std::fill(m.pair_time.begin(), m.pair_time.end(), 0.0);
  std::fill(m.was_in.begin(), m.was_in.end(), 0);
  std::fill(m.ever_in.begin(), m.ever_in.end(), 0);
  m.have_prev = m.prev_face_in_downswing = m.went_through_window = false;
}

const std::vector<double>& FeasibilityMonitor::pairClearances_m() const {
  return m_impl->clearance;
}
const std::vector<std::string>& FeasibilityMonitor::pairNames() const {
  return m_impl->geo.pair_names;
}

}  // namespace golfdrive::golfer
