// The golfer-model extensions (golfer/extensions.h): off they leave the
// model untouched; on they keep the address pose and change the swing the
// way their physics says (lumbar: more X-factor as the joint softens, the
// plain model as it stiffens; pelvis_range; shoulder_girdle), with the
// power balance intact; bad parameters are InputErrors.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "golfer/golfer.h"
#include "golfer/golfer_internal.h"
#include "../common/default_golfer.h"
#include "../common/input_error_of.h"

namespace golfdrive::golfer {
namespace {

using testing_util::inputErrorOf;

const shaft::RigidClub& club() { return test_support::defaultRigidClub(); }
const AddressPose& address() { return test_support::defaultAddress(); }

SwingResult swing(const GolferParams& g) {
  SwingSettings s;
  s.sample_interval_s = 0.001;
  return simulateSwing(g, club(), address(), ActivationSchedule{}, s);
}

int column(const SwingResult& r, const std::string& name) {
  for (size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return int(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// A column's value at the sample nearest time t.
double at(const SwingResult& r, const std::string& name, double t) {
  const int c = column(r, name);
  const std::vector<double>* best = &r.rows.front();
  for (const auto& row : r.rows)
    if (std::abs(row[0] - t) < std::abs((*best)[0] - t)) best = &row;
  return (*best)[c];
}

// What the thesis compares (Sec. 4.3, Fig. 4.8): the X-factor at the top
// of the backswing, the pelvis at impact (the ball plane), the clubhead speed.
struct Effects {
  double x_factor_top_rad, pelvis_impact_rad, thorax_top_rad, speed_mps;
};
Effects effects(const SwingResult& r) {
  EXPECT_TRUE(r.crossing.found);
  return {at(r, "x_factor_rad", r.top_of_backswing_s),
          at(r, "pelvis_rotation_global_rad", r.crossing.time_s),
          at(r, "thorax_rotation_global_rad", r.top_of_backswing_s), r.crossing.speed_mps};
}
void print(const char* what, const SwingResult& r) {
  const Effects e = effects(r);
  std::printf("  %-28s X-factor at top %6.1f deg, thorax at top %6.1f deg, pelvis at impact "
              "%6.1f deg, %.1f mph there (peak %.1f mph), power balance %.1e\n",
              what, units::radToDeg(e.x_factor_top_rad), units::radToDeg(e.thorax_top_rad),
              units::radToDeg(e.pelvis_impact_rad), units::mpsToMph(e.speed_mps),
              units::mpsToMph(r.peak_clubhead_speed_mps), r.powerBalanceError());
}

const SwingResult& plainSwing() {
  static const SwingResult r = swing(GolferParams{});
  return r;
}

GolferParams lumbar(double stiffness_Nm_per_rad) {
  GolferParams g;
  g.extensions.lumbar.enabled = true;
  g.extensions.lumbar.stiffness_Nm_per_rad = stiffness_Nm_per_rad;
  return g;
}

TEST(Extensions, OffTheSwingIsBitForBitThePlainModels) {
  // Every field set away from its default, every extension off.
  GolferParams touched;
  GolferExtensions& e = touched.extensions;
  e.lumbar = {false, 7.0, 3.0, 250.0};
  e.pelvis_range = {false, 3.0, 0.2};
  e.shoulder_girdle = {false, 2000.0, 700.0};
  const SwingResult& a = plainSwing();
  const SwingResult b = swing(touched);
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) ASSERT_EQ(a.rows[i], b.rows[i]) << "row " << i;
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.crossing.speed_mps, b.crossing.speed_mps);
  EXPECT_EQ(a.energy_end_J, b.energy_end_J);
  EXPECT_EQ(a.active_work_J, b.active_work_J);
}

TEST(Extensions, SegmentAngleColumnsFollowTheirDefinitions) {
  const SwingResult& r = plainSwing();
  const int pelvis = column(r, "pelvis_rotation_rad");
  const int pelvis_g = column(r, "pelvis_rotation_global_rad");
  const int thorax = column(r, "thorax_rotation_global_rad"), x = column(r, "x_factor_rad");
  // The new columns come after every existing one (consumers find columns
  // by name, and the drive appends its shaft columns after these).
  EXPECT_EQ(r.columns.back(), "x_factor_rad");
  for (const auto& row : r.rows) {
    // The pelvis turns on a pin about Ground +Y on its slider: its global
    // angle is its joint coordinate.
    EXPECT_NEAR(row[pelvis_g], row[pelvis], 1e-12);
    EXPECT_NEAR(row[x], row[thorax] - row[pelvis_g], 1e-12);
  }
  // The backswing turns the shoulders away from the target (-) further
  // than the pelvis, so the X-factor at the top is negative.
  const Effects e = effects(r);
  EXPECT_LT(e.thorax_top_rad, -1.0);
  EXPECT_LT(e.x_factor_top_rad, 0.0);
  print("plain", r);
}

TEST(Extensions, AddressIsThePlainModelsAndTheSwingStartsAtRest) {
  GolferParams all;
  for (const ExtensionInfo& info : extensionCatalog()) enableExtension(all.extensions, info.name);
  GolferSystem plain(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  GolferSystem ext(all, club(), address(), ActivationSchedule{}, SwingSettings{});
  const SimTK::State& sp = plain.state();
  const SimTK::State& se = ext.state();
  const Vec3 fp = plain.faceCentreInGround(sp), fe = ext.faceCentreInGround(se);
  EXPECT_NEAR(fp.x, fe.x, 1e-12);
  EXPECT_NEAR(fp.y, fe.y, 1e-12);
  EXPECT_NEAR(fp.z, fe.z, 1e-12);
  for (int c = 0; c < kNumCoords; ++c) {
    const Coord k = Coord(c);
    const SimTK::Transform Xp = plain.coordinateBody(k).getBodyTransform(sp);
    const SimTK::Transform Xe = ext.coordinateBody(k).getBodyTransform(se);
    EXPECT_LT((Xp.p() - Xe.p()).norm(), 1e-12) << jointTable()[c].name;
    EXPECT_LT((Xp.R().x() - Xe.R().x()).norm() + (Xp.R().y() - Xe.R().y()).norm(), 1e-12)
        << jointTable()[c].name;
  }
  EXPECT_LT(ext.loopError(), 1e-12);
  // 13 + lumbar + two girdle sliders, all at rest at address, the new ones
  // at their neutral zero.
  EXPECT_EQ(se.getNU(), sp.getNU() + 3);
  EXPECT_EQ(se.getU().normInf(), 0.0);
  EXPECT_EQ(se.getQ().size(), sp.getQ().size() + 3);
  // The extensions' coordinates are the last columns of the swing, zero at address.
  SwingSettings s;
  s.duration_s = 0.05;
  s.sample_interval_s = 0.01;
  const SwingResult r = simulateSwing(all, club(), address(), ActivationSchedule{}, s);
  const std::vector<std::string> cols = extensionColumns(all.extensions);
  ASSERT_EQ(cols.size(), 3u);
  for (const std::string& c : cols) EXPECT_EQ(r.rows.front()[column(r, c)], 0.0) << c;
  EXPECT_EQ(r.columns.back(), cols.back());
}

TEST(Extensions, ASofterLumbarJointGivesMoreXFactorAtTheTop) {
  const Effects plain = effects(plainSwing());
  double previous = std::abs(plain.x_factor_top_rad);
  for (double k : {200.0, 50.0, 20.0}) {
    const SwingResult r = swing(lumbar(k));
    const Effects e = effects(r);
    char what[64];
    std::snprintf(what, sizeof what, "lumbar %g N·m/rad", k);
    print(what, r);
    std::printf("  %-28s lumbar rotation at top %.1f deg, torso_rotation %.1f deg\n", "",
                units::radToDeg(at(r, "lumbar_rotation_rad", r.top_of_backswing_s)),
                units::radToDeg(at(r, "torso_rotation_rad", r.top_of_backswing_s)));
    EXPECT_GT(std::abs(e.x_factor_top_rad), previous + 0.01) << k;
    previous = std::abs(e.x_factor_top_rad);
  }
}

TEST(Extensions, AStiffLumbarJointIsThePlainModel) {
  // Locked, the lumbar segment and the pelvis are the plain model's pelvis.
  // The joint gives under the lumbar and torso torques by about T/k (1e-3
  // rad at 1e5 N·m/rad), so the swing's departure from the plain model
  // falls as 1/k: tenfold from 1e4 to 1e5 N·m/rad, where the X-factor is
  // within 0.2 deg and the crossing speed within 0.1 mph (the integrator's
  // own reproducibility criterion, docs/golfer.md).
  const Effects plain = effects(plainSwing());
  const Effects e4 = effects(swing(lumbar(1e4)));
  const SwingResult r = swing(lumbar(1e5));
  const Effects e5 = effects(r);
  print("lumbar 1e5 N·m/rad", r);
  EXPECT_NEAR(e5.x_factor_top_rad, plain.x_factor_top_rad, units::degToRad(0.2));
  EXPECT_NEAR(units::mpsToMph(e5.speed_mps), units::mpsToMph(plain.speed_mps), 0.1);
  EXPECT_LT(std::abs(e5.speed_mps - plain.speed_mps), 0.2 * std::abs(e4.speed_mps - plain.speed_mps));
}

TEST(Extensions, PowerBalancesWithTheLumbarJoint) {
  const SwingResult r = swing(lumbar(20.0));
  const double plain = plainSwing().powerBalanceError();
  EXPECT_LT(r.powerBalanceError(), std::max(3.0 * plain, 1e-3));
  // The lumbar generator works: more active work than the plain model's.
  EXPECT_GT(r.active_work_J, plainSwing().active_work_J);
  std::printf("  power balance: plain %.1e, lumbar %.1e; active work %.1f J vs %.1f J\n", plain,
              r.powerBalanceError(), r.active_work_J, plainSwing().active_work_J);
}

TEST(Extensions, AWiderPelvisRangeTurnsThePelvisFurther) {
  GolferParams g;
  g.extensions.pelvis_range.enabled = true;  // breakpoints x2
  const SwingResult r = swing(g);
  print("pelvis_range x2", r);
  const SwingResult& p = plainSwing();
  const double top_plain = at(p, "pelvis_rotation_global_rad", p.top_of_backswing_s);
  const double top = at(r, "pelvis_rotation_global_rad", r.top_of_backswing_s);
  std::printf("  pelvis at top %.1f deg (plain %.1f deg)\n", units::radToDeg(top),
              units::radToDeg(top_plain));
  EXPECT_LT(top, top_plain - 0.02);  // further back at the top
}

// Largest lead-shoulder protraction between address and the ball plane.
double peakLeadProtraction_m(const SwingResult& r) {
  const int c = column(r, "lead_shoulder_protraction_m");
  double peak = -1.0;
  for (const auto& row : r.rows)
    if (row[0] <= r.crossing.time_s) peak = std::max(peak, row[c]);
  return peak;
}

TEST(Extensions, TheArmsPullTheShoulderGirdlesForward) {
  // In the downswing the arms and club pull outward on the shoulders: the
  // lead girdle protracts (+), by a spring's 1/k (the pull hardly depends
  // on a few centimetres of give): half as far on a twice stiffer girdle.
  GolferParams g;
  g.extensions.shoulder_girdle.enabled = true;
  const SwingResult soft = swing(g);
  g.extensions.shoulder_girdle.stiffness_N_per_m *= 2;
  const SwingResult stiff = swing(g);
  print("shoulder_girdle 10 kN/m", soft);
  print("shoulder_girdle 20 kN/m", stiff);
  const double lead_soft = peakLeadProtraction_m(soft), lead_stiff = peakLeadProtraction_m(stiff);
  std::printf("  peak lead protraction before impact %.1f mm (10 kN/m), %.1f mm (20 kN/m)\n",
              1e3 * lead_soft, 1e3 * lead_stiff);
  EXPECT_GT(lead_soft, 0.01);
  EXPECT_LT(lead_soft, 0.08);  // inside the girdle's few-centimetre range
  EXPECT_NEAR(lead_stiff / lead_soft, 0.5, 0.1);
}

TEST(Extensions, BadParametersAreInputErrors) {
  GolferExtensions e;
  EXPECT_NE(inputErrorOf([&] { setExtensionParameter(e, "lumbar", "stiffness_Nm_per_rad", -1); })
                .find("stiffness_Nm_per_rad = -1 is out of range [5, 100000]"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { setExtensionParameter(e, "lumbar", "max_torque_Nm", NAN); })
                .find("max_torque_Nm"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { setExtensionParameter(e, "lumbar", "stiffness", 10); })
                .find("known: stiffness_Nm_per_rad, damping_Nms_per_rad, max_torque_Nm"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { enableExtension(e, "spine"); }).find("unknown golfer extension 'spine'"),
            std::string::npos);
  EXPECT_EQ(e.lumbar.stiffness_Nm_per_rad, LumbarExtension{}.stiffness_Nm_per_rad);  // unchanged
  // Set directly, an enabled extension's bad value stops the golfer's
  // construction (and the address solve); a disabled one is not checked.
  GolferParams g;
  g.extensions.shoulder_girdle.stiffness_N_per_m = 10.0;
  EXPECT_EQ(inputErrorOf([&] { validateGolfer(g); }), "no InputError");
  g.extensions.shoulder_girdle.enabled = true;
  EXPECT_NE(inputErrorOf([&] {
              GolferSystem s(g, club(), address(), ActivationSchedule{}, SwingSettings{});
            }).find("shoulder_girdle: stiffness_N_per_m = 10 is out of range [1000, 1e+06] N/m"),
            std::string::npos);
  g.extensions = {};
  g.extensions.pelvis_range.enabled = true;
  g.extensions.pelvis_range.breakpoint_scale = 0.0;
  EXPECT_NE(inputErrorOf([&] { solveAddress(g, club(), AddressOptions{}); }).find("breakpoint_scale"),
            std::string::npos);
}

TEST(Extensions, TheCatalogIsAParameterVector) {
  const std::vector<ExtensionInfo> cat = extensionCatalog();
  ASSERT_EQ(cat.size(), 3u);
  EXPECT_EQ(cat[0].name, "lumbar");
  EXPECT_EQ(cat[1].name, "pelvis_range");
  EXPECT_EQ(cat[2].name, "shoulder_girdle");
  const GolferExtensions defaults;
  GolferExtensions e;
  for (const ExtensionInfo& info : cat) {
    EXPECT_FALSE(extensionEnabled(defaults, info.name));
    EXPECT_FALSE(info.description.empty());
    for (const ExtensionParameter& p : info.parameters) {
      // The catalog's default is the struct's, inside its range.
      EXPECT_EQ(extensionParameter(defaults, info.name, p.name), p.default_value) << p.name;
      EXPECT_LE(p.min, p.default_value);
      EXPECT_GE(p.max, p.default_value);
      EXPECT_FALSE(p.source.empty()) << p.name;
      // Set by name, read back by name: the range's midpoint.
      const double mid = 0.5 * (p.min + p.max);
      setExtensionParameter(e, info.name, p.name, mid);
      EXPECT_EQ(extensionParameter(e, info.name, p.name), mid) << p.name;
    }
  }
  EXPECT_EQ(e.lumbar.max_torque_Nm, 200.0);
  EXPECT_EQ(e.shoulder_girdle.damping_Ns_per_m, 1000.0);
  EXPECT_TRUE(extensionColumns(e).empty());  // nothing enabled
  enableExtension(e, "lumbar");
  EXPECT_TRUE(e.lumbar.enabled);
  EXPECT_EQ(extensionColumns(e), std::vector<std::string>{"lumbar_rotation_rad"});
}

}  // namespace
}  // namespace golfdrive::golfer
