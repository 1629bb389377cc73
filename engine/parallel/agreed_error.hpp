#pragma once
// An error that every rank of a decomposed run throws at the same point, with the lowest
// failing rank's message. A rank that throws anything else alone would leave the others
// waiting in their next exchange, so the command line aborts the whole job on those.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

class AgreedError : public std::runtime_error {
 public:
  // What the failing rank met, so that every rank treats it as one process treats that
  // error: a file that cannot be written stops a study at its checkpoints (WriteError), a
  // damaged checkpoint is set aside and the run restarts (DamagedCheckpoint).
  enum class Kind : std::uint8_t { error, write, damaged_checkpoint };
  explicit AgreedError(const std::string& what, Kind kind = Kind::error) : std::runtime_error(what), kind_(kind) {}
  [[nodiscard]] Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// One rank's failure before the ranks agree on it (message empty: none).
struct RankFailure {
  std::string message;
  AgreedError::Kind kind = AgreedError::Kind::error;
  // What `e` says, and its kind (an AgreedError keeps its own).
  static RankFailure of(const std::exception& e);
};

// Collective: throws AgreedError ("rank R: error", the failure's kind) on every rank when
// any rank's failure is not empty; the lowest such rank's.
void throw_if_any_rank_failed(RankTransport& ranks, const RankFailure& failure);
inline void throw_if_any_rank_failed(RankTransport& ranks, const std::string& error) {
  throw_if_any_rank_failed(ranks, RankFailure{error});
}

// Runs work() when `rank` is 0 and returns what it threw (nothing elsewhere), for the ranks
// to agree on.
[[nodiscard]] RankFailure failure_on_rank_zero(int rank, const std::function<void()>& work);

// Collective: runs work() on rank 0 alone (what touches the files); what it throws is
// thrown on every rank as an AgreedError of its kind.
inline void on_rank_zero(RankTransport& ranks, const std::function<void()>& work) {
  throw_if_any_rank_failed(ranks, failure_on_rank_zero(ranks.rank(), work));
}

}  // namespace vesph
