#include "core/synth/motion_script.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fc {
namespace {

struct Range {
  double lo = 1e9, hi = -1e9;
  void add(double v) { lo = std::min(lo, v); hi = std::max(hi, v); }
};

// Extremes of the Euler angles of the poses the script produces (not of its key values).
struct Extremes {
  Range yaw, pitch, roll, tx, ty, tz, occluder, light;
};
Extremes extremesOf(const MotionScript& s) {
  const HeadPose start = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));
  Extremes e;
  for (int f = 0; f < s.frameCount(); ++f) {
    const HeadPose p = s.pose(f, start);
    const EulerDeg a = p.euler();
    e.yaw.add(a.yaw);
    e.pitch.add(a.pitch);
    e.roll.add(a.roll);
    e.tx.add(p.translation.x());
    e.ty.add(p.translation.y());
    e.tz.add(p.translation.z() - 500);
    e.occluder.add(s.at(f).occluder);
    e.light.add(s.at(f).light);
  }
  return e;
}

TEST(MotionScript, SingleAxisRotationsHitTheIssuesExtremes) {
  const struct {
    const char* name;
    double limit;
    Range Extremes::*axis;
  } cases[] = {{"yaw", 45, &Extremes::yaw}, {"pitch", 30, &Extremes::pitch}, {"roll", 30, &Extremes::roll}};
  for (const auto& c : cases) {
    const Extremes e = extremesOf(MotionScript::builtin(c.name));
    EXPECT_NEAR((e.*(c.axis)).hi, c.limit, 1e-6) << c.name;
    EXPECT_NEAR((e.*(c.axis)).lo, -c.limit, 1e-6) << c.name;
    // ... and only that axis moves.
    for (Range Extremes::*other : {&Extremes::yaw, &Extremes::pitch, &Extremes::roll})
      if (other != c.axis) EXPECT_LT(std::max(std::abs((e.*other).lo), std::abs((e.*other).hi)), 1e-6) << c.name;
  }
}

TEST(MotionScript, TranslationAndDepthMoveWithoutRotating) {
  const Extremes t = extremesOf(MotionScript::builtin("translation"));
  EXPECT_NEAR(t.tx.hi, 80, 1e-9);
  EXPECT_NEAR(t.tx.lo, -80, 1e-9);
  EXPECT_NEAR(t.ty.hi, 60, 1e-9);
  EXPECT_LT(std::abs(t.yaw.hi) + std::abs(t.yaw.lo), 1e-9);
  const Extremes d = extremesOf(MotionScript::builtin("depth"));
  EXPECT_GT(d.tz.hi, 300);   // back ...
  EXPECT_LT(d.tz.lo, -100);  // ... and forth
  EXPECT_LT(std::abs(d.tx.hi) + std::abs(d.ty.hi), 1e-9);
}

TEST(MotionScript, EveryBuiltinStartsFrontalAndEndsWhereItStarted) {
  const HeadPose start = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));
  for (const std::string& name : MotionScript::builtinNames()) {
    const MotionScript s = MotionScript::builtin(name);
    EXPECT_EQ(s.name(), name);
    EXPECT_LT(rotationErrorDeg(s.pose(0, start), start), 1e-9) << name;
    const HeadPose last = s.pose(s.frameCount() - 1, start);
    EXPECT_LT(rotationErrorDeg(last, start), 1e-9) << name;
    EXPECT_LT((last.translation - start.translation).norm(), 1e-9) << name;
  }
}

TEST(MotionScript, DriftIsAThousandSlowFramesBackToFrontal) {
  const MotionScript s = MotionScript::builtin("drift");
  EXPECT_EQ(s.frameCount(), 1000);
  const HeadPose start = HeadPose::fromEuler({}, Eigen::Vector3d(0, 0, 500));
  double maxStep = 0, maxAngle = 0;
  for (int f = 1; f < s.frameCount(); ++f) {
    maxStep = std::max(maxStep, rotationErrorDeg(s.pose(f, start), s.pose(f - 1, start)));
    maxAngle = std::max(maxAngle, rotationErrorDeg(s.pose(f, start), start));
  }
  EXPECT_LT(maxStep, 0.5) << "slow: under half a degree per frame";
  EXPECT_GT(maxAngle, 20) << "but it does go somewhere";
}

TEST(MotionScript, CombinedMovesEveryAxisAtOnce) {
  const MotionScript s = MotionScript::builtin("combined");
  const MotionKey k = s.at(45);
  EXPECT_NE(k.yaw, 0);
  EXPECT_NE(k.pitch, 0);
  EXPECT_NE(k.roll, 0);
  EXPECT_NE(k.tx, 0);
  EXPECT_NE(k.ty, 0);
  EXPECT_NE(k.tz, 0);
}

TEST(MotionScript, LightingAndOccluderCasesChangeTheirChannels) {
  const Extremes l = extremesOf(MotionScript::builtin("lighting"));
  EXPECT_LT(l.light.lo, 0.5);
  EXPECT_GT(l.light.hi, 1.0);
  const Extremes o = extremesOf(MotionScript::builtin("occluder"));
  EXPECT_NEAR(o.occluder.hi, 0.3, 1e-12);
  EXPECT_EQ(o.occluder.lo, 0.0);
  const MotionScript occ = MotionScript::builtin("occluder");
  EXPECT_EQ(occ.at(occ.frameCount() - 1).occluder, 0.0) << "the hand leaves before the end (recovery frames)";
}

TEST(MotionScript, KeysAreHitExactlyAndEasedBetween) {
  const MotionScript s("t", {MotionKey{0}, [] { MotionKey k; k.frame = 10; k.yaw = 20; return k; }()}, 11);
  EXPECT_EQ(s.at(0).yaw, 0);
  EXPECT_EQ(s.at(10).yaw, 20);
  EXPECT_NEAR(s.at(5).yaw, 10, 1e-12);           // smoothstep is symmetric
  EXPECT_LT(s.at(1).yaw, 20.0 / 10 * 0.5);        // eases out of the first key
  EXPECT_EQ(s.at(-3).yaw, 0);
  EXPECT_EQ(s.at(50).yaw, 20);
}

TEST(MotionScript, ResamplingKeepsTheExtremesOnTheNewLength) {
  const MotionScript s = MotionScript::builtin("yaw").resampled(61);
  EXPECT_EQ(s.frameCount(), 61);
  const Extremes e = extremesOf(s);
  EXPECT_NEAR(e.yaw.hi, 45, 1e-6);
  EXPECT_NEAR(e.yaw.lo, -45, 1e-6);
  EXPECT_THROW(s.resampled(1), MotionScriptError);
  EXPECT_THROW(MotionScript::builtin("yaw").resampled(3), MotionScriptError) << "4 keys cannot fit 3 frames";
}

TEST(MotionScript, TextFormatRoundTrips) {
  for (const std::string& name : MotionScript::builtinNames()) {
    const MotionScript s = MotionScript::builtin(name);
    std::stringstream text;
    s.write(text);
    const MotionScript back = MotionScript::parse(text, name);
    ASSERT_EQ(back.frameCount(), s.frameCount()) << name;
    ASSERT_EQ(back.keys().size(), s.keys().size()) << name;
    for (int f = 0; f < s.frameCount(); f += 7) {
      const MotionKey a = s.at(f), b = back.at(f);
      EXPECT_NEAR(a.yaw, b.yaw, 1e-9);
      EXPECT_NEAR(a.tz, b.tz, 1e-9);
      EXPECT_NEAR(a.light, b.light, 1e-9);
      EXPECT_NEAR(a.lightAzimuth, b.lightAzimuth, 1e-9);
      EXPECT_NEAR(a.occluder, b.occluder, 1e-9);
    }
  }
}

TEST(MotionScript, HandWrittenFileWithFewColumnsAndComments) {
  std::istringstream text(
      "# a nod\n"
      "frames 50\n"
      "columns frame pitch tz   # only what moves\n"
      "0   0   0\n"
      "20  25  -40\n"
      "\n"
      "40  0   0\n");
  const MotionScript s = MotionScript::parse(text, "nod");
  EXPECT_EQ(s.frameCount(), 50);
  EXPECT_EQ(s.at(20).pitch, 25);
  EXPECT_EQ(s.at(20).tz, -40);
  EXPECT_EQ(s.at(20).yaw, 0);
  EXPECT_EQ(s.at(20).light, 1.0);
  EXPECT_EQ(s.at(20).lightAzimuth, kDefaultLightAzimuthDeg);
  EXPECT_EQ(s.at(45).pitch, 0) << "held after the last key";
}

TEST(MotionScript, BadFilesAreRejectedWithTheLine) {
  auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      MotionScript::parse(in, "bad");
    } catch (const MotionScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("columns frame wobble\n0 1\n").find("bad:1: unknown column 'wobble'"), std::string::npos);
  EXPECT_NE(error("columns frame yaw\n0 0\n5 x\n").find("bad:3:"), std::string::npos);
  EXPECT_NE(error("0 0\n").find("'columns'"), std::string::npos);
  EXPECT_NE(error("columns frame yaw\n0 0 0\n").find("too many"), std::string::npos);
  EXPECT_NE(error("columns frame yaw\n5 0\n2 0\n").find("increase"), std::string::npos);
  EXPECT_NE(error("frames 3\ncolumns frame yaw\n0 0\n9 0\n").find("shorter"), std::string::npos);
  EXPECT_NE(error("# nothing\n").find("no key rows"), std::string::npos);
  EXPECT_THROW(MotionScript::fromNameOrFile("no-such-motion"), MotionScriptError);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(MotionScript, FilesAreNamedAfterTheirStemAndErrorsAfterTheirPath) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto good = dir / "fc_nod.txt", bad = dir / "fc_bad_motion.txt";
  std::ofstream(good) << "columns frame pitch\n0 0\n10 20\n";
  std::ofstream(bad) << "columns frame pitch\n0 0\n10 x\n";
  const MotionScript s = MotionScript::fromNameOrFile(good.string());
  EXPECT_EQ(s.name(), "fc_nod");
  EXPECT_EQ(s.at(10).pitch, 20);
  try {
    MotionScript::load(bad);
    ADD_FAILURE() << "no error";
  } catch (const MotionScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string() + ":3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace fc
