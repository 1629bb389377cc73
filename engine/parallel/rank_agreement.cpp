#include "engine/parallel/rank_agreement.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace vesph {

std::string text_from_rank_zero(RankTransport& ranks, const std::string& text) {
  RankTransport::Buffer mine;
  if (ranks.rank() == 0) {
    mine.resize(text.size());
    std::memcpy(mine.data(), text.data(), text.size());
  }
  const RankTransport::Buffer first = ranks.all_gather(mine).at(0);
  return std::string(reinterpret_cast<const char*>(first.data()), first.size());
}

std::int64_t number_from_rank_zero(RankTransport& ranks, std::int64_t number) {
  RankTransport::Buffer mine;
  if (ranks.rank() == 0) {
    mine.resize(sizeof number);
    std::memcpy(mine.data(), &number, sizeof number);
  }
  const RankTransport::Buffer first = ranks.all_gather(mine).at(0);
  if (first.size() != sizeof number) throw std::logic_error("number_from_rank_zero: rank 0 sent no number");
  std::memcpy(&number, first.data(), sizeof number);
  return number;
}

int largest_on_any_rank(RankTransport& ranks, int value) {
  RankTransport::Buffer mine(sizeof value);
  std::memcpy(mine.data(), &value, sizeof value);
  int largest = value;
  for (const RankTransport::Buffer& b : ranks.all_gather(mine)) {
    int v = 0;
    std::memcpy(&v, b.data(), sizeof v);
    largest = std::max(largest, v);
  }
  return largest;
}

}  // namespace vesph
