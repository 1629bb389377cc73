// The slab decomposition's refusals, without MPI: a decomposition that cannot work is
// refused when the run is made, naming the numbers, before any rank sends anything.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "engine/parallel/agreed_error.hpp"
#include "engine/parallel/rank_transport.hpp"
#include "engine/parallel/slab_domain.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"

namespace vesph {
namespace {

// Ranks that are never asked to communicate.
class SilentRanks final : public RankTransport {
 public:
  SilentRanks(int rank, int size) : rank_(rank), size_(size) {}
  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }
  std::vector<Buffer> exchange(const std::vector<int>&, const std::vector<Buffer>&) override {
    throw std::logic_error("a refused decomposition communicated");
  }
  std::vector<Buffer> all_gather(const Buffer&) override { throw std::logic_error("a refused decomposition communicated"); }
  std::shared_ptr<RankTransport> first(int) override { throw std::logic_error("a refused decomposition communicated"); }
  std::vector<Buffer> gather_to_first(const Buffer&) override {
    throw std::logic_error("a refused decomposition communicated");
  }

 private:
  int rank_, size_;
};

std::string refusal(const SceneSpec& spec, int ranks) {
  try {
    Simulation sim(spec, std::make_shared<SilentRanks>(0, ranks));
  } catch (const AgreedError& e) {
    return e.what();
  }
  return {};
}

// L_y = 6, cutoff 4 dx = 1.6 and skin 0.1 cutoff: a reach of 1.76, so slabs of 2 (three
// ranks) work and slabs of 1.5 (four ranks) do not.
TEST(SlabDomain, SlabsThinnerThanTheReachAreRefusedNamingTheNumbers) {
  const SceneSpec spec = parse_scene_text(R"({
    "box": [4.8, 6.0, 4.8], "dx": 0.4,
    "fluid": {"density": 1.0, "solvent_viscosity": 1.0, "sound_speed": 20.0},
    "shear_rate": 1.0, "run": {"strain": 0.1}})");
  const std::string four = refusal(spec, 4);
  EXPECT_NE(four.find("4 slabs"), std::string::npos) << four;
  EXPECT_NE(four.find("1.5"), std::string::npos) << four;   // the slab
  EXPECT_NE(four.find("1.76"), std::string::npos) << four;  // the reach
  EXPECT_NE(four.find("at most 3 ranks"), std::string::npos) << four;
  EXPECT_NE(refusal(spec, 40).find("at most 3 ranks"), std::string::npos);
  // One rank is the whole box, whatever its size: nothing to refuse (and nothing sent).
  EXPECT_NO_THROW(SlabDomain(std::make_shared<SilentRanks>(0, 1), spec.box, 100.0));
}

}  // namespace
}  // namespace vesph
