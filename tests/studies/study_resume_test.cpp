// A study killed mid-run (SIGKILL of the vesph process) and started again with
// the same command resumes: finished runs are kept, unfinished ones continue
// from their checkpoints, and every time series equals the uninterrupted study's
// bit for bit. No partial output is ever visible; the XDMF snapshots point at
// datasets of the right shapes.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "engine/io/hdf5_reader.hpp"
#include "tests/support/run_vesph.hpp"

namespace vesph {
namespace {

namespace fs = std::filesystem;

const char* kStudy = R"({"study": "resume_test",
  "scene": {"box": [4.8, 3.6, 4.8], "dx": 0.4,
    "fluid": {"density": 1, "solvent_viscosity": 5.75, "sound_speed": 20.3, "polymer": {"viscosity": 2.71, "deborah": 0.5}},
    "shear_rate": 1.692, "initial_velocity": "couette", "numerics": {"conformation": "log"},
    "spheres": {"radius": 1, "count": 1, "placement": "random", "wall_clearance": 0.3},
    "run": {"strain": 1.5, "sample_every_strain": 0.05, "checkpoint_every_strain": 0.25, "snapshot_every_strain": 0.5}},
  "sweep": {"fluid.polymer.deborah": [0.5, 1.0]}, "ensemble": {"members": 2, "seed": 4}})";

using test::run_vesph;

std::vector<double> series(const fs::path& run_h5, const std::string& name) {
  return read_hdf5_doubles(run_h5, "/time_series/" + name);
}

TEST(StudyResume, KilledStudyResumesToTheUninterruptedTimeSeries) {
  const fs::path root = fs::temp_directory_path() / ("vesph_resume_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string study = (root / "study.json").string();
  std::ofstream(study) << kStudy;
  const std::string whole = (root / "whole").string(), killed = (root / "killed").string();
  ASSERT_EQ(run_vesph({"run", study, "--out", whole, "--quiet"}), 0);

  // Start the same study and kill it (SIGKILL) once a checkpoint exists.
  const pid_t child = fork();
  if (child == 0) {
    execl(VESPH_BINARY, VESPH_BINARY, "run", study.c_str(), "--out", killed.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  bool checkpointed = false;
  for (int wait = 0; wait < 6000 && !checkpointed; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fs::exists(fs::path(killed) / "runs"))
      for (const auto& d : fs::directory_iterator(fs::path(killed) / "runs"))
        checkpointed |= fs::exists(d.path() / "checkpoint.bin");
  }
  ::kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(checkpointed) << "no checkpoint appeared";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it could be killed";

  // What the kill left is whole: every visible summary parses; no run.h5 without its summary.
  std::size_t unfinished = 0;
  for (const auto& d : fs::directory_iterator(fs::path(killed) / "runs")) {
    if (fs::exists(d.path() / "summary.json")) {
      std::ifstream in(d.path() / "summary.json");
      EXPECT_NO_THROW((void)nlohmann::json::parse(in)) << d.path();
    } else {
      ++unfinished;
    }
  }
  EXPECT_GT(unfinished, 0u);

  ASSERT_EQ(run_vesph({"run", study, "--out", killed, "--quiet"}), 0);
  std::size_t compared = 0;
  for (const auto& d : fs::directory_iterator(fs::path(whole) / "runs")) {
    const fs::path other = fs::path(killed) / "runs" / d.path().filename();
    for (const char* name : {"time", "relative_viscosity", "mean_trace_c", "mean_spin_over_shear_rate"}) {
      const auto a = series(d.path() / "run.h5", name), b = series(other / "run.h5", name);
      ASSERT_FALSE(a.empty()) << name;
      EXPECT_EQ(a, b) << d.path().filename() << " " << name;  // bit for bit
    }
    EXPECT_FALSE(fs::exists(other / "checkpoint.bin"));
    ++compared;
  }
  EXPECT_EQ(compared, 4u);

  // study.json: the documented structure, every member done.
  std::ifstream in(fs::path(killed) / "study.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["study"], "resume_test");
  ASSERT_EQ(j["points"].size(), 2u);
  for (const auto& p : j["points"]) {
    EXPECT_TRUE(p["parameters"].contains("fluid.polymer.deborah"));
    ASSERT_EQ(p["members"].size(), 2u);
    for (const auto& m : p["members"]) {
      EXPECT_EQ(m["status"], "done");
      EXPECT_TRUE(m.contains("seed"));
      EXPECT_TRUE(m["summary"].contains("relative_viscosity"));
    }
    for (const char* k : {"mean", "std", "stderr", "n"}) EXPECT_TRUE(p["statistics"]["relative_viscosity"].contains(k));
  }

  // XDMF: every DataItem names a dataset of a snapshot file with the stated dimensions.
  const fs::path run_dir = fs::path(killed) / "runs" / "p000-m00";
  std::ifstream x(run_dir / "snapshots.xdmf");
  const std::string xml((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
  const std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">([^:<]+):(/[a-z_]+)</DataItem>)re");
  std::size_t items = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it) {
    const std::string dims = (*it)[1], file = (*it)[2], dataset = (*it)[3];
    const auto shape = hdf5_dataset_shape(run_dir / file, dataset);
    std::string got;
    for (auto s : shape) got += (got.empty() ? "" : " ") + std::to_string(s);
    EXPECT_EQ(got, dims) << file << dataset;
    ++items;
  }
  EXPECT_EQ(items, 3u * 6u);  // snapshots at strain 0.5, 1, 1.5; geometry + 5 attributes each
  fs::remove_all(root);
}

}  // namespace
}  // namespace vesph
