#pragma once
// What the ranks of a decomposed run agree on outside its steps: rank 0's word (it alone
// reads the files) told to all, and a signal any rank saw. Collective: every rank calls them.
#include <cstdint>
#include <string>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

// Rank 0's text (the others' argument is not read), on every rank.
[[nodiscard]] std::string text_from_rank_zero(RankTransport& ranks, const std::string& text);
// Rank 0's number, on every rank.
[[nodiscard]] std::int64_t number_from_rank_zero(RankTransport& ranks, std::int64_t number);
// The largest of the ranks' values (a stop signal one rank saw is every rank's).
[[nodiscard]] int largest_on_any_rank(RankTransport& ranks, int value);

}  // namespace vesph
