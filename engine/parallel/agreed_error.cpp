#include "engine/parallel/agreed_error.hpp"

#include <cstring>

namespace vesph {

void throw_if_any_rank_failed(RankTransport& ranks, const std::string& error) {
  RankTransport::Buffer mine(error.size());
  std::memcpy(mine.data(), error.data(), error.size());
  const std::vector<RankTransport::Buffer> all = ranks.all_gather(mine);
  for (std::size_t r = 0; r < all.size(); ++r)
    if (!all[r].empty())
      throw AgreedError("rank " + std::to_string(r) + ": " +
                        std::string(reinterpret_cast<const char*>(all[r].data()), all[r].size()));
}

}  // namespace vesph
