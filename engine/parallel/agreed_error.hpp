#pragma once
// An error that every rank of a decomposed run throws at the same point, with the lowest
// failing rank's message. A rank that throws anything else alone would leave the others
// waiting in their next exchange, so the command line aborts the whole job on those.
#include <stdexcept>
#include <string>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

class AgreedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collective: throws AgreedError ("rank R: error") on every rank when any rank's `error`
// is not empty.
void throw_if_any_rank_failed(RankTransport& ranks, const std::string& error);

}  // namespace vesph
