// Reading fit inputs from a study's study.json (the workbench's format) and from CSV.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fitting/data/csv_table.hpp"
#include "fitting/io/results_input.hpp"

namespace vesph::fitting {
namespace {

std::string make_study() {
  const auto dir = std::filesystem::temp_directory_path() / "vesph_results_input_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "study.json") << R"({"study": "t", "points": [
    {"parameters": {"spheres.volume_fraction": 0.1, "fluid.polymer.deborah": 1.0},
     "members": [{"status": "done", "summary": {"spheres": {"count": 6, "volume_fraction": 0.0982}}}],
     "statistics": {"relative_viscosity": {"mean": 1.40, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 2.3, "stderr": 0.05, "n": 4}}},
    {"parameters": {"spheres.volume_fraction": 0.1, "fluid.polymer.deborah": 0.1},
     "members": [{"status": "done", "summary": {"spheres": {"count": 6, "volume_fraction": 0.0982}}}],
     "statistics": {"relative_viscosity": {"mean": 1.30, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 0.021, "stderr": 0.001, "n": 4}}},
    {"parameters": {"spheres.volume_fraction": 0.05, "fluid.polymer.deborah": 0.1},
     "members": [{"status": "pending"}, {"status": "done", "summary": {"spheres": {"count": 4, "volume_fraction": 0.0654}}}],
     "statistics": {"relative_viscosity": {"mean": 1.14, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 0.020, "stderr": 0.001, "n": 4}}}]})";
  return dir.string();
}

TEST(ResultsInput, StudyGivesTheLowestDeOfEachVolumeFractionAtThePlacedPhi) {
  const PhiData d = read_phi_data(make_study());
  ASSERT_EQ(d.volume_fraction.size(), 2u);
  // Whole spheres: the runs placed 0.0654 and 0.0982 where 0.05 and 0.1 were asked for; the
  // law is fitted to what was simulated, and the request is kept beside it.
  EXPECT_DOUBLE_EQ(d.volume_fraction[0], 0.0654);
  EXPECT_DOUBLE_EQ(d.volume_fraction[1], 0.0982);
  ASSERT_EQ(d.requested_volume_fraction.size(), 2u);
  EXPECT_DOUBLE_EQ(d.requested_volume_fraction[0], 0.05);
  EXPECT_DOUBLE_EQ(d.relative_viscosity[1], 1.30);  // De = 0.1, not 1
  EXPECT_NE(d.note.find("placed"), std::string::npos) << d.note;
}

TEST(ResultsInput, AStudyPointWithoutAFinishedRunIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "vesph_results_input_unfinished";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "study.json") << R"({"study": "t", "points": [
    {"parameters": {"spheres.volume_fraction": 0.05}, "members": [{"status": "done", "summary": {"spheres": {"volume_fraction": 0.0654}}}],
     "statistics": {"relative_viscosity": {"mean": 1.14, "stderr": 0.01, "n": 1}}},
    {"parameters": {"spheres.volume_fraction": 0.1}, "members": [{"status": "pending"}],
     "statistics": {"relative_viscosity": {"mean": 1.3, "stderr": 0.01, "n": 1}}}]})";
  try {
    (void)read_phi_data(dir.string());
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("placed"), std::string::npos) << e.what();
  }
}

TEST(ResultsInput, StudyScalingDataAreGroupedByVolumeFraction) {
  const auto groups = read_scaling_data(make_study(), "mean_conformation_excess");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_DOUBLE_EQ(groups[1].volume_fraction, 0.1);
  EXPECT_EQ(groups[1].deborah.size(), 2u);
  EXPECT_EQ(groups[1].stderr_.size(), 2u);
  EXPECT_THROW((void)read_scaling_data(make_study(), "no_such_quantity"), DataError);
}

// Bad η_r(φ) and De-scaling tables each name their file, row or column.
TEST(ResultsInput, BadCsvTablesNameTheRowOrColumn) {
  const auto dir = std::filesystem::temp_directory_path() / "vesph_results_input_csv";
  std::filesystem::create_directories(dir);
  struct Case {
    const char* csv;
    bool scaling;
    const char* fragment;
  };
  const Case cases[] = {
      {"volume_fraction,relative_viscosity\n-0.1,1.1\n0.1,1.3\n", false, "row 1: volume_fraction must lie in [0, 1)"},
      {"volume_fraction,relative_viscosity\n0.1,1.1\n1.2,1.3\n", false, "row 2: volume_fraction must lie in [0, 1)"},
      {"volume_fraction,relative_viscosity\n0.1,1.3\n", false, "needs at least two volume fractions"},
      {"volume_fraction,relative_viscosity\n0.05,-1.1\n0.1,1.3\n", false, "row 1: relative_viscosity must be positive"},
      {"volume_fraction,relative_viscosity,relative_viscosity_sterr\n0.05,1.1,0.1\n0.1,1.3,0.1\n", false,
       "unknown column 'relative_viscosity_sterr'"},
      {"volume_fraction,relative_viscosity,relative_viscosity_stderr\n0.05,1.1,0\n0.1,1.3,0.1\n", false,
       "row 1, column relative_viscosity_stderr"},
      {"deborah,mean_conformation_excess,phi\n0.1,0.02,0.05\n", true, "unknown column 'phi'"},
      {"deborah,mean_conformation_excess,mean_conformation_excess_stderr\n0.1,0.02,-1\n", true,
       "row 1, column mean_conformation_excess_stderr"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const auto file = dir / ("case" + std::to_string(k++) + ".csv");
    std::ofstream(file) << c.csv;
    try {
      if (c.scaling) (void)read_scaling_data(file.string(), "mean_conformation_excess");
      else (void)read_phi_data(file.string());
      ADD_FAILURE() << "accepted: " << c.csv;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
}

TEST(ResultsInput, DirectoryWithoutStudyJsonIsAClearError) {
  const auto dir = std::filesystem::temp_directory_path() / "vesph_results_input_empty";
  std::filesystem::create_directories(dir);
  try {
    (void)read_phi_data(dir.string());
    FAIL();
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("study.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace vesph::fitting
