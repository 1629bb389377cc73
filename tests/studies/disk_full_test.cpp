// A study whose disk fills up (a 500 kB tmpfs) names the file and the system's reason,
// keeps the runs that finished, starts no more, records none of them as failed, writes
// study.json from what finished, and continues with the same command once there is room.
// Skipped where this machine does not allow mounting a tmpfs (mounting needs root).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/run_vesph.hpp"

namespace vesph {
namespace {

namespace fs = std::filesystem;
using test::run_vesph;

const char* kStudy = R"({"study": "disk_full", "scene": {"box": [0.8, 0.8, 2.0], "dx": 0.1, "cutoff": 0.4,
  "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 42.3},
  "shear_rate": 2.0, "initial_velocity": "couette",
  "run": {"strain": 0.3, "average_from_strain": 0.1, "sample_every_strain": 0.05}},
  "sweep": {"fluid.solvent_viscosity": [5.75, 6.0, 6.5]}})";

TEST(DiskFull, StudyKeepsWhatFinishedNamesTheFileAndContinuesLater) {
  const fs::path root = fs::temp_directory_path() / ("vesph_disk_full_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path mount = root / "tiny";
  fs::create_directories(mount);
  if (std::system(("mount -t tmpfs -o size=500k tmpfs " + mount.string() + " 2>/dev/null").c_str()) != 0) {
    fs::remove_all(root);
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): the disk-full path is untested on this machine";
  }
  const std::string study = (root / "study.json").string();
  std::ofstream(study) << kStudy;
  const std::string out = (mount / "s").string(), err = (root / "err.txt").string();
  // One thread: the runs go one after another, so the disk fills at a known point.
  const int rc = run_vesph({"--threads", "1", "run", study, "--out", out, "--quiet"}, err);
  std::stringstream message;
  message << std::ifstream(err).rdbuf();
  const fs::path kept = root / "kept";
  fs::copy(out, kept, fs::copy_options::recursive);
  std::system(("umount " + mount.string()).c_str());

  EXPECT_EQ(rc, 1) << message.str();
  EXPECT_NE(message.str().find("cannot write '" + out), std::string::npos) << message.str();
  EXPECT_NE(message.str().find("No space left on device"), std::string::npos) << message.str();
  std::size_t finished = 0;
  for (const auto& d : fs::directory_iterator(kept / "runs")) {
    EXPECT_FALSE(fs::exists(d.path() / "error.json")) << d.path() << ": a full disk is not the run's failure";
    finished += fs::exists(d.path() / "summary.json");
  }
  EXPECT_GE(finished, 1u);
  EXPECT_LT(finished, 3u);
  const auto j = nlohmann::json::parse(std::ifstream(kept / "study.json"));
  EXPECT_EQ(j["runs"]["finished"].get<std::size_t>(), finished);

  // With room again (a copy on the ordinary disk), the same command finishes the rest.
  fs::remove(kept / ".vesph.lock");
  EXPECT_EQ(run_vesph({"run", study, "--out", kept.string(), "--quiet"}), 0);
  const auto done = nlohmann::json::parse(std::ifstream(kept / "study.json"));
  EXPECT_EQ(done["runs"]["finished"].get<std::size_t>(), 3u);
  fs::remove_all(root);
}

}  // namespace
}  // namespace vesph
