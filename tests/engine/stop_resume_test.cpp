// A run stopped on request (RunControl::stop_requested, what SIGTERM sets) at any step,
// in the middle of a sample or on a sample's last step, resumes from its checkpoint to the
// uninterrupted run's time series bit for bit, the sampled dissipation included (it reads
// 1/d, which a resume must rebuild before the next sample when no step comes first).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "engine/run/simulation.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

std::string scene() {
  test::SphereCase c;  // one sphere in shear, Oldroyd-B: every observer is live
  c.deborah = 0.5;
  c.strain = 0.3;
  return c.json();
}

TimeSeries stopped_and_resumed(std::int64_t stop_after_steps, const std::string& checkpoint) {
  std::filesystem::remove(checkpoint);
  std::int64_t steps = 0;
  RunControl control;
  control.checkpoint_file = checkpoint;
  control.stop_requested = [&] { return ++steps == stop_after_steps ? 15 : 0; };
  {
    Simulation sim(parse_scene_text(scene()));
    EXPECT_THROW((void)sim.run(control), RunInterrupted);
  }
  control.stop_requested = {};
  Simulation resumed(parse_scene_text(scene()));
  RunResult r = resumed.run(control);
  EXPECT_GE(r.resumed_from_sample, 0);
  return r.series;
}

TEST(StopResume, StoppedAnywhereTheRunResumesBitForBit) {
  Simulation whole(parse_scene_text(scene()));
  const RunResult reference = whole.run();
  const SceneSpec spec = parse_scene_text(scene());
  const double interval = spec.run.duration / std::llround(spec.run.duration / spec.run.sample_interval);
  const std::int64_t per_sample = std::llround(interval / whole.time_step());
  ASSERT_GT(per_sample, 2);
  const std::string checkpoint =
      (std::filesystem::temp_directory_path() / ("vesph_stop_resume_" + std::to_string(::getpid()) + ".bin")).string();
  for (const std::int64_t at : {2 * per_sample + per_sample / 2, 3 * per_sample}) {  // mid-sample, a sample's last step
    const TimeSeries resumed = stopped_and_resumed(at, checkpoint);
    for (const auto& name : reference.series.names())
      EXPECT_EQ(reference.series.column(name), resumed.column(name)) << name << " after a stop at step " << at;
  }
  std::filesystem::remove(checkpoint);
}

}  // namespace
}  // namespace vesph
