// The concurrent pipeline: every frame of a file source arrives in order; a slow consumer of
// a live source makes frames drop instead of queueing (latency stays bounded by the queue
// capacities); settings and the rig change while it runs; errors stop it and are reported.
#include "core/clone/clone_pipeline.h"
#include "core/clone/image_sequence_source.h"
#include "tests/clone/drawn_face_fixture.h"

#include <gtest/gtest.h>

#include <thread>

namespace fc {
namespace {

using test::DrawnFace;

std::unique_ptr<FrameSource> turningHead(const DrawnFace& fx, int frames, bool live, int loops = 1) {
  std::vector<cv::Mat> images;
  std::vector<HeadPose> poses;
  for (int i = 0; i < frames; ++i) {
    const HeadPose p = HeadPose::fromEuler({i * 0.5, 0, 0}, fx.start.translation);
    images.push_back(fx.draw(fx.restFace, p));
    poses.push_back(p);
  }
  return std::make_unique<MemoryFrameSource>(images, 30, loops, poses, live);
}

std::unique_ptr<ClonePipeline> pipelineFor(const DrawnFace& fx, std::unique_ptr<FrameSource> src,
                                           std::optional<QueuePolicy> policy = {}) {
  PipelineOptions o;
  o.analyser = fx.truthPoseOptions();
  o.policy = policy;
  return std::make_unique<ClonePipeline>(std::move(src), std::make_shared<Retargeter>(fx.rig, fx.mesh),
                                         TrackerFactory{}, fx.initialiser(), o,
                                         std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
}

TEST(ClonePipeline, FileSourceDeliversEveryFrameInOrderWithTimings) {
  DrawnFace fx;
  auto p = pipelineFor(fx, turningHead(fx, 20, false));
  p->start();
  int expected = 0;
  while (auto f = p->next(std::chrono::milliseconds(5000))) {
    EXPECT_EQ(f->index, expected++);
    EXPECT_EQ(f->positions.rows(), fx.mesh.vertexCount());
    EXPECT_GE(f->timing.latencyMs, f->timing.deformMs);
    EXPECT_NE(f->status, CloneStatus::Searching);
    if (f->index == 19) {
      // 9.5° of yaw by the last frame: the avatar's transform turned with the head.
      EXPECT_NEAR(Eigen::AngleAxisd(f->avatarTransform.linear()).angle() * 180 / M_PI, 9.5, 1e-6);
    }
  }
  EXPECT_EQ(expected, 20);
  EXPECT_TRUE(p->finished());
  EXPECT_FALSE(p->error());
  const PipelineStats s = p->stats();
  EXPECT_EQ(s.droppedBeforeAnalysis + s.droppedBeforeDeformation + s.droppedAtOutput, 0);
}

TEST(ClonePipeline, SlowConsumerOfALiveSourceDropsFramesInsteadOfQueueing) {
  DrawnFace fx;
  auto p = pipelineFor(fx, turningHead(fx, 10, true, 6));
  std::vector<int> seen;
  size_t maxInFlight = 0;
  p->setCallback([&](ClonedFrame&& f) {
    seen.push_back(f.index);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));  // a consumer slower than capture
  });
  p->start();
  while (!p->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  p->stop();
  (void)maxInFlight;
  const PipelineStats s = p->stats();
  EXPECT_EQ(s.captured, 60);
  EXPECT_GT(s.droppedBeforeAnalysis + s.droppedBeforeDeformation, 0);
  EXPECT_EQ(long(seen.size()), s.delivered);
  EXPECT_LT(s.delivered, s.captured);
  // What arrives is always newer than what arrived before (drops never reorder).
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
}

TEST(ClonePipeline, GainChangeWhileRunningTakesEffect) {
  DrawnFace fx;
  // A face that opens its mouth after calibration, over and over.
  std::vector<cv::Mat> images;
  std::vector<HeadPose> poses;
  const FeatureTable open = knownExpression("mouth_open", fx.rig, fx.rest);
  for (int i = 0; i < 30; ++i) {
    images.push_back(fx.draw(fx.faceWith(open * std::clamp((i - 10) / 6.0, 0.0, 1.0)), fx.start));
    poses.push_back(fx.start);
  }
  auto p = pipelineFor(fx, std::make_unique<MemoryFrameSource>(images, 30, 1, poses));
  CloneSettings s;
  s.smoothing = false;
  p->setSettings(s);
  p->start();
  double withGain = 0, withoutGain = 0;
  while (auto f = p->next(std::chrono::milliseconds(5000))) {
    if (f->index == 20) {
      withGain = f->avatarDisplacements.norm();
      s.retarget.gain = 0;  // the user turns expressions off
      p->setSettings(s);
    }
    if (f->index == 29) withoutGain = f->avatarDisplacements.norm();
  }
  EXPECT_GT(withGain, 5.0);  // mesh units: the mouth opened on the avatar
  EXPECT_EQ(withoutGain, 0.0);
  EXPECT_EQ(p->settings().retarget.gain, 0.0);
}

TEST(ClonePipeline, NewRigWhileRunningIsUsedForLaterFrames) {
  DrawnFace fx;
  auto p = pipelineFor(fx, turningHead(fx, 12, false));
  auto second = std::make_shared<Retargeter>(fx.rig, fx.mesh);
  p->start();
  bool sawSecond = false;
  while (auto f = p->next(std::chrono::milliseconds(5000))) {
    if (f->index == 3) p->setRetargeter(second);
    if (f->retargeter == second) sawSecond = true;
  }
  EXPECT_TRUE(sawSecond);
}

class ThrowingSource : public FrameSource {
 public:
  std::optional<SourceFrame> next() override { throw FrameSourceError("disk gone"); }
  bool live() const override { return false; }
  double fps() const override { return 30; }
  int frameCount() const override { return -1; }
  std::string describe() const override { return "throwing"; }
};

TEST(ClonePipeline, SourceErrorStopsThePipelineAndIsReported) {
  DrawnFace fx;
  auto p = pipelineFor(fx, std::make_unique<ThrowingSource>());
  p->start();
  EXPECT_FALSE(p->next(std::chrono::milliseconds(5000)));
  ASSERT_TRUE(p->error());
  EXPECT_NE(p->error()->find("disk gone"), std::string::npos);
}

TEST(ClonePipeline, StopMidStreamJoinsAndCanBeCalledTwice) {
  DrawnFace fx;
  auto p = pipelineFor(fx, turningHead(fx, 10, false, 100));
  p->start();
  ASSERT_TRUE(p->next(std::chrono::milliseconds(5000)));
  p->stop();
  EXPECT_FALSE(p->running());
  p->stop();
  EXPECT_LT(p->stats().captured, 1000);
}

}  // namespace
}  // namespace fc
