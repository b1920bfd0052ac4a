// Headless replay frames: Simbody decorations are drawn (not a blank
// image), a moved body moves in the picture, and the PNG is written.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "scenarios/replay/render.h"

using namespace golfdrive::scenarios;

namespace {

struct Pendulum {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::MobilizedBody::Pin pin;
  Pendulum() {
    matter.setShowDefaultGeometry(false);
    SimTK::Body::Rigid body(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1)));
    body.addDecoration(SimTK::Transform(), SimTK::DecorativeSphere(0.1).setColor(SimTK::Red));
    body.addDecoration(SimTK::Transform(SimTK::Vec3(0, 0.5, 0)),
                       SimTK::DecorativeCylinder(0.02, 0.5).setColor(SimTK::Blue));
    pin = SimTK::MobilizedBody::Pin(matter.updGround(), SimTK::Transform(SimTK::Vec3(0, 1.5, 0)), body,
                                    SimTK::Transform(SimTK::Vec3(0, 1.0, 0)));
    system.realizeTopology();
  }
  SimTK::State at(double angle) {
    SimTK::State s = system.getDefaultState();
    pin.setOneQ(s, 0, angle);
    system.realize(s, SimTK::Stage::Position);
    return s;
  }
};

// Share of pixels that differ from the background colour of the corner.
double coverage(const RgbImage& im) {
  long differing = 0;
  for (size_t i = 0; i < im.rgb.size(); i += 3)
    if (im.rgb[i] != im.rgb[0] || im.rgb[i + 1] != im.rgb[1] || im.rgb[i + 2] != im.rgb[2]) ++differing;
  return double(differing) / (im.width * im.height);
}

const Camera kFaceOn{{0, 1.0, 4.0}, {0, 1.0, 0}};

}  // namespace

TEST(ReplayRender, DrawsDecorationsAndTheyMove) {
  Pendulum p;
  FrameRenderer renderer(320, 240);
  const RgbImage a = renderer.render(p.system, p.at(0.0), kFaceOn, {});
  const RgbImage b = renderer.render(p.system, p.at(0.8), kFaceOn, {});
  ASSERT_EQ(a.rgb.size(), 320u * 240u * 3u);
  EXPECT_GT(coverage(a), 0.005);  // the sphere and rod are visible
  EXPECT_LT(coverage(a), 0.5);
  long changed = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) changed += a.rgb[i] != b.rgb[i];
  EXPECT_GT(changed, 300);  // the swung pendulum is elsewhere in the frame
  // Extra geometry in Ground (a trajectory line) adds pixels.
  const RgbImage c = renderer.render(
      p.system, p.at(0.0), kFaceOn,
      {SimTK::DecorativeLine(SimTK::Vec3(-1, 0.2, 0), SimTK::Vec3(1, 2, 0)).setColor(SimTK::Black)});
  EXPECT_GT(coverage(c), coverage(a));
}

TEST(ReplayRender, WritesPng) {
  Pendulum p;
  FrameRenderer renderer(64, 48);
  const auto path = (std::filesystem::temp_directory_path() / "golfdrive_frame_test.png").string();
  std::remove(path.c_str());
  writePng(path, renderer.render(p.system, p.at(0.3), kFaceOn, {}));
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  EXPECT_THROW(writePng("/no/such/dir/x.png", RgbImage{2, 2, std::vector<std::uint8_t>(12)}), std::exception);
}
