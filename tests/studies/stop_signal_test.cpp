// SIGTERM (what a batch scheduler sends before its wall-time kill) stops a run or a study
// at the next step boundary with a checkpoint and exit code 4; the same command then
// resumes, and every time series equals the uninterrupted one bit for bit, although the
// signal came in the middle of a sample interval, far from any scheduled checkpoint.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "engine/io/hdf5_reader.hpp"
#include "tests/support/run_vesph.hpp"

namespace vesph {
namespace {

namespace fs = std::filesystem;
using test::run_vesph;

// The pure Oldroyd-B matrix between walls: no companion run, a few seconds of stepping.
const char* kScene = R"({"box": [0.8, 0.8, 2.0], "dx": 0.1, "cutoff": 0.4,
  "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 42.3, "polymer": {"viscosity": 2.71, "deborah": 0.5}},
  "shear_rate": 2.0, "initial_velocity": "couette", "numerics": {"conformation": "log"},
  "run": {"strain": 2, "average_from_strain": 1, "sample_every_strain": 0.25, "checkpoint_every_strain": 1}})";

std::map<std::string, std::vector<double>> all_series(const fs::path& run_h5) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& name : hdf5_group_members(run_h5, "/time_series"))
    out[name] = read_hdf5_doubles(run_h5, "/time_series/" + name);
  return out;
}

// Starts `vesph run input --out out`, sends SIGTERM a moment after it holds its output
// directory, and returns its exit code (−1 if it did not exit normally).
int terminated_run(const std::string& input, const std::string& out, double after_seconds) {
  const pid_t child = fork();
  if (child == 0) {
    execl(VESPH_BINARY, VESPH_BINARY, "run", input.c_str(), "--out", out.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  for (int wait = 0; wait < 3000 && !fs::exists(fs::path(out) / ".vesph.lock"); ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::duration<double>(after_seconds));
  ::kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StopSignal, TerminatedRunCheckpointsExitsFourAndResumesBitForBit) {
  const fs::path root = fs::temp_directory_path() / ("vesph_stop_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string scene = (root / "scene.json").string();
  std::ofstream(scene) << kScene;
  const std::string whole = (root / "whole").string(), stopped = (root / "stopped").string();
  ASSERT_EQ(run_vesph({"run", scene, "--out", whole, "--quiet"}), 0);

  ASSERT_EQ(terminated_run(scene, stopped, 0.7), 4) << "not stopped by SIGTERM with exit code 4 (finished first?)";
  EXPECT_TRUE(fs::exists(fs::path(stopped) / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(fs::path(stopped) / "summary.json"));
  ASSERT_EQ(run_vesph({"run", scene, "--out", stopped, "--quiet"}), 0);
  const auto a = all_series(fs::path(whole) / "run.h5"), b = all_series(fs::path(stopped) / "run.h5");
  ASSERT_FALSE(a.empty());
  for (const auto& [name, values] : a) EXPECT_EQ(values, b.at(name)) << name;  // bit for bit
  fs::remove_all(root);
}

TEST(StopSignal, TerminatedStudyKeepsWhatFinishedAndResumesBitForBit) {
  const fs::path root = fs::temp_directory_path() / ("vesph_stop_study_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string study = (root / "study.json").string();
  std::ofstream(study) << R"({"study": "stop_test", "scene": )" << kScene
                       << R"(, "sweep": {"fluid.polymer.deborah": [0.5, 1.0]}})";
  const std::string whole = (root / "whole").string(), stopped = (root / "stopped").string();
  ASSERT_EQ(run_vesph({"run", study, "--out", whole, "--quiet"}), 0);

  ASSERT_EQ(terminated_run(study, stopped, 0.7), 4);
  EXPECT_TRUE(fs::exists(fs::path(stopped) / "study.json"));  // written from what finished
  for (const auto& d : fs::directory_iterator(fs::path(stopped) / "runs"))
    EXPECT_FALSE(fs::exists(d.path() / "error.json")) << d.path() << ": an interrupted run is not a failed one";
  ASSERT_EQ(run_vesph({"run", study, "--out", stopped, "--quiet"}), 0);
  for (const auto& d : fs::directory_iterator(fs::path(whole) / "runs")) {
    const auto a = all_series(d.path() / "run.h5");
    const auto b = all_series(fs::path(stopped) / "runs" / d.path().filename() / "run.h5");
    for (const auto& [name, values] : a) EXPECT_EQ(values, b.at(name)) << d.path().filename() << " " << name;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace vesph
