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
     "statistics": {"relative_viscosity": {"mean": 1.40, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 2.3, "stderr": 0.05, "n": 4}}},
    {"parameters": {"spheres.volume_fraction": 0.1, "fluid.polymer.deborah": 0.1},
     "statistics": {"relative_viscosity": {"mean": 1.30, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 0.021, "stderr": 0.001, "n": 4}}},
    {"parameters": {"spheres.volume_fraction": 0.05, "fluid.polymer.deborah": 0.1},
     "statistics": {"relative_viscosity": {"mean": 1.14, "std": 0.02, "stderr": 0.01, "n": 4},
                    "mean_conformation_excess": {"mean": 0.020, "stderr": 0.001, "n": 4}}}]})";
  return dir.string();
}

TEST(ResultsInput, StudyGivesTheLowestDeOfEachVolumeFraction) {
  const PhiData d = read_phi_data(make_study());
  ASSERT_EQ(d.volume_fraction.size(), 2u);
  EXPECT_DOUBLE_EQ(d.volume_fraction[0], 0.05);
  EXPECT_DOUBLE_EQ(d.relative_viscosity[1], 1.30);  // De = 0.1, not 1
  EXPECT_FALSE(d.note.empty());
}

TEST(ResultsInput, StudyScalingDataAreGroupedByVolumeFraction) {
  const auto groups = read_scaling_data(make_study(), "mean_conformation_excess");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_DOUBLE_EQ(groups[1].volume_fraction, 0.1);
  EXPECT_EQ(groups[1].deborah.size(), 2u);
  EXPECT_EQ(groups[1].stderr_.size(), 2u);
  EXPECT_THROW((void)read_scaling_data(make_study(), "no_such_quantity"), DataError);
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
