// One writer per output directory: while one process holds DIR, a second `vesph run`
// into it refuses with a clear message (exit 1) and writes nothing; once the holder is
// gone (as after kill -9: the kernel drops the lock), the same command runs.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "engine/io/directory_lock.hpp"
#include "tests/support/run_vesph.hpp"

namespace vesph {
namespace {

namespace fs = std::filesystem;

using test::run_vesph;

TEST(OutputLock, ASecondWriterIntoTheSameDirectoryRefusesAndTheFirstIsUnharmed) {
  const fs::path root = fs::temp_directory_path() / ("vesph_lock_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path scene = root / "scene.json", out = root / "out", log = root / "stderr.txt";
  std::ofstream(scene) << R"({"box": [0.8, 0.8, 1.0], "dx": 0.1, "fluid": {"density": 1, "solvent_viscosity": 1,
    "sound_speed": 10}, "shear_rate": 1.0, "initial_velocity": "couette", "run": {"strain": 0.1}})";
  {
    std::optional<DirectoryLock> holder(std::in_place, out.string());
    EXPECT_THROW(DirectoryLock second(out.string()), std::runtime_error);
    EXPECT_EQ(run_vesph({"run", scene.string(), "--out", out.string(), "--quiet"}, log.string()), 1);
    std::ifstream in(log);
    const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(message.find("another vesph process is writing to " + out.string()), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }
  EXPECT_EQ(run_vesph({"run", scene.string(), "--out", out.string(), "--quiet"}, log.string()), 0);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace vesph
