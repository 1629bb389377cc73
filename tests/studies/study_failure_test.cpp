// A study in which one run goes unstable: that run is recorded with its error, the
// others complete, and the study's statistics list it as failed. Atomic output:
// a writer that fails leaves neither the file nor its temporary behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/io/atomic_file.hpp"
#include "engine/io/hdf5_reader.hpp"
#include "studies/study/study_output.hpp"
#include "studies/study/study_runner.hpp"

namespace vesph::studies {
namespace {

namespace fs = std::filesystem;

// A one-run study of a small sheared Newtonian box, run for `strain`.
StudyPlan tiny_study(const std::string& name, double strain) {
  nlohmann::json d = nlohmann::json::parse(R"({
    "scene": {"box": [0.8, 0.8, 1.0], "dx": 0.1, "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 10},
              "shear_rate": 1.0, "initial_velocity": "couette", "run": {"sample_every_strain": 0.01}}})");
  d["study"] = name;
  d["scene"]["run"]["strain"] = strain;
  return plan_study(parse_study(d, "."));
}

TEST(StudyFailure, AnUnstableRunIsRecordedAndTheOthersComplete) {
  nlohmann::json d = nlohmann::json::parse(R"({"study": "failure_test",
    "scene": {"box": [0.8, 0.8, 1.0], "dx": 0.1, "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 10},
              "shear_rate": 1.0, "initial_velocity": "couette", "run": {"strain": 0.2, "sample_every_strain": 0.01}},
    "sweep": {"numerics.time_step": [0.0005, 0.05]}})");
  const StudyPlan plan = plan_study(parse_study(d, "."));
  const fs::path dir = fs::temp_directory_path() / ("vesph_failure_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const RunnerReport report = run_study(plan, dir.string(), {true, false});
  EXPECT_EQ(report.completed, 1u);
  EXPECT_EQ(report.failed, 1u);
  ASSERT_TRUE(fs::exists(dir / "runs" / "p001-m00" / "error.json"));
  std::ifstream in(dir / "runs" / "p001-m00" / "error.json");
  const auto error = nlohmann::json::parse(in);
  EXPECT_EQ(error["kind"], "instability");
  EXPECT_NE(error["error"].get<std::string>().find("step"), std::string::npos) << error["error"];
  const nlohmann::json study = aggregate_study(plan, dir.string());
  EXPECT_EQ(study["points"][0]["members"][0]["status"], "done");
  EXPECT_EQ(study["points"][1]["members"][0]["status"], "failed");
  EXPECT_EQ(study["runs"]["failed"], 1);
  // A second invocation skips both (the failure is not retried unless asked).
  const RunnerReport again = run_study(plan, dir.string(), {true, false});
  EXPECT_EQ(again.skipped, 2u);
  // An edited study pointed at the same directory is refused instead of mixing results.
  d["sweep"]["numerics.time_step"] = {0.0004, 0.05};
  EXPECT_THROW((void)run_study(plan_study(parse_study(d, ".")), dir.string(), {true, false}), std::runtime_error);
  fs::remove_all(dir);
}

// A damaged checkpoint in a study's run directory is set aside (renamed, kept), the run
// restarts from the beginning and says so in its summary.
TEST(StudyFailure, ADamagedCheckpointIsSetAsideAndTheRunRestarts) {
  const StudyPlan plan = tiny_study("damaged_checkpoint_test", 0.2);
  const fs::path dir = fs::temp_directory_path() / ("vesph_damaged_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path run = dir / "runs" / plan.runs[0].id;
  fs::create_directories(run);
  std::ofstream(run / "scene.json") << plan.runs[0].scene.dump(2) << "\n";
  std::ofstream(run / "checkpoint.bin") << "VSPHCK04 and then nothing a checkpoint holds";
  const RunnerReport report = run_study(plan, dir.string(), {true, false});
  EXPECT_EQ(report.completed, 1u);
  EXPECT_TRUE(fs::exists(run / "checkpoint.bin.damaged"));
  std::ifstream in(run / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["restarted_after_damaged_checkpoint"], (run / "checkpoint.bin.damaged").string());
  fs::remove_all(dir);
}

// A finished run whose summary.json or run.h5 does not read back is redone, its files
// set aside, instead of counting as done (or aborting the study naming no file).
TEST(StudyFailure, AFinishedRunThatDoesNotReadBackIsRedone) {
  const StudyPlan plan = tiny_study("unreadable_test", 0.1);
  const fs::path dir = fs::temp_directory_path() / ("vesph_unreadable_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path run = dir / "runs" / plan.runs[0].id;
  ASSERT_EQ(run_study(plan, dir.string(), {true, false}).completed, 1u);
  auto truncate = [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) / 2); };
  truncate(run / "summary.json");
  EXPECT_EQ(run_study(plan, dir.string(), {true, false}).completed, 1u);
  EXPECT_TRUE(fs::exists(run / "summary.json.damaged"));
  truncate(run / "run.h5");
  EXPECT_EQ(run_study(plan, dir.string(), {true, false}).completed, 1u);
  EXPECT_TRUE(fs::exists(run / "run.h5.damaged-2") || fs::exists(run / "run.h5.damaged"));
  EXPECT_EQ(run_study(plan, dir.string(), {true, false}).skipped, 1u);  // now intact
  // One flipped bit in the data of a dataset (the file still opens, the data checksum fails).
  {
    const auto time = read_hdf5_doubles((run / "run.h5").string(), "/time_series/time");
    const double value = time[time.size() / 2];
    std::ifstream in(run / "run.h5", std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), {}};
    const auto at = bytes.find(std::string(reinterpret_cast<const char*>(&value), sizeof value));
    ASSERT_NE(at, std::string::npos);
    bytes[at + 1] ^= 0x01;
    std::ofstream(run / "run.h5", std::ios::binary | std::ios::trunc) << bytes;
  }
  fs::remove(run / "run.h5.damaged");
  fs::remove(run / "run.h5.damaged-2");
  EXPECT_EQ(run_study(plan, dir.string(), {true, false}).completed, 1u);
  EXPECT_TRUE(fs::exists(run / "run.h5.damaged"));
  EXPECT_EQ(run_study(plan, dir.string(), {true, false}).skipped, 1u);
  EXPECT_NO_THROW(aggregate_study(plan, dir.string()));
  fs::remove_all(dir);
}

TEST(AtomicOutput, AFailedWriteLeavesNoFileAndNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("vesph_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string target = (dir / "summary.json").string();
  EXPECT_THROW(write_atomically(target,
                                [](const std::string& temporary) {
                                  std::ofstream(temporary) << "{\"half\": ";
                                  throw std::runtime_error("interrupted");
                                }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir));
  write_text_atomically(target, "{}\n");
  EXPECT_TRUE(fs::exists(target));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vesph::studies
