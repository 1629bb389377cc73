#include "engine/parallel/mpi_transport.hpp"

#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace vesph {
namespace {

constexpr int kSizeTag = 7101, kDataTag = 7102;

int message_count(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT_MAX))
    throw std::length_error("a decomposed run's message of " + std::to_string(bytes) + " bytes exceeds MPI's int count");
  return static_cast<int>(bytes);
}

class MpiTransport final : public RankTransport {
 public:
  explicit MpiTransport(MPI_Comm comm, std::size_t round_bytes = INT_MAX) : round_bytes_(round_bytes) {
    MPI_Comm_dup(comm, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }
  ~MpiTransport() override {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Comm_free(&comm_);
  }
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;

  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }

  std::vector<Buffer> exchange(const std::vector<int>& peers, const std::vector<Buffer>& outgoing) override {
    const std::size_t n = peers.size();
    if (outgoing.size() != n) throw std::logic_error("exchange: one buffer per peer");
    // Sizes first, so that each receive is posted with its length.
    std::vector<std::uint64_t> send_size(n), recv_size(n);
    std::vector<MPI_Request> requests(2 * n);
    for (std::size_t k = 0; k < n; ++k)
      MPI_Irecv(&recv_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, comm_, &requests[k]);
    for (std::size_t k = 0; k < n; ++k) {
      send_size[k] = outgoing[k].size();
      MPI_Isend(&send_size[k], 1, MPI_UINT64_T, peers[k], kSizeTag, comm_, &requests[n + k]);
    }
    MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
    std::vector<Buffer> incoming(n);
    for (std::size_t k = 0; k < n; ++k) {
      incoming[k].resize(recv_size[k]);
      MPI_Irecv(incoming[k].data(), message_count(recv_size[k]), MPI_BYTE, peers[k], kDataTag, comm_, &requests[k]);
    }
    for (std::size_t k = 0; k < n; ++k)
      MPI_Isend(outgoing[k].data(), message_count(outgoing[k].size()), MPI_BYTE, peers[k], kDataTag, comm_,
                &requests[n + k]);
    MPI_Waitall(static_cast<int>(2 * n), requests.data(), MPI_STATUSES_IGNORE);
    return incoming;
  }

  std::vector<Buffer> all_gather(const Buffer& mine) override {
    const auto ranks = static_cast<std::size_t>(size_);
    std::uint64_t my_size = mine.size();
    std::vector<std::uint64_t> sizes(ranks);
    MPI_Allgather(&my_size, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, comm_);
    std::vector<Buffer> out(ranks);
    std::uint64_t longest = 0;
    for (std::size_t r = 0; r < ranks; ++r) {
      out[r].resize(sizes[r]);
      longest = std::max(longest, sizes[r]);
    }
    // Rounds of at most `piece` bytes from each rank, so that Allgatherv's int counts and
    // offsets hold however much is gathered (a whole run's fluid can pass 2 GiB).
    const std::uint64_t piece = std::max<std::uint64_t>(1, round_bytes_ / ranks);
    std::vector<int> counts(ranks), offsets(ranks);
    Buffer round;
    for (std::uint64_t from = 0; from < longest; from += piece) {
      std::size_t total = 0;
      for (std::size_t r = 0; r < ranks; ++r) {
        offsets[r] = static_cast<int>(total);
        counts[r] = static_cast<int>(sizes[r] > from ? std::min(piece, sizes[r] - from) : 0);
        total += static_cast<std::size_t>(counts[r]);
      }
      round.resize(total);
      MPI_Allgatherv(mine.data() + std::min<std::uint64_t>(from, my_size), counts[static_cast<std::size_t>(rank_)], MPI_BYTE,
                     round.data(), counts.data(), offsets.data(), MPI_BYTE, comm_);
      for (std::size_t r = 0; r < ranks; ++r)
        std::copy(round.begin() + offsets[r], round.begin() + offsets[r] + counts[r], out[r].begin() + static_cast<std::ptrdiff_t>(from));
    }
    return out;
  }

  std::vector<Buffer> gather_to_first(const Buffer& mine) override {
    const auto ranks = static_cast<std::size_t>(size_);
    std::uint64_t my_size = mine.size();
    std::vector<std::uint64_t> sizes(ranks);
    MPI_Gather(&my_size, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, 0, comm_);
    std::uint64_t longest = my_size;
    MPI_Allreduce(MPI_IN_PLACE, &longest, 1, MPI_UINT64_T, MPI_MAX, comm_);  // the rounds, alike on every rank
    std::vector<Buffer> out(rank_ == 0 ? ranks : 0);
    for (std::size_t r = 0; r < out.size(); ++r) out[r].resize(sizes[r]);
    const std::uint64_t piece = std::max<std::uint64_t>(1, round_bytes_ / ranks);
    std::vector<int> counts(ranks), offsets(ranks);
    Buffer round;
    for (std::uint64_t from = 0; from < longest; from += piece) {
      std::size_t total = 0;
      if (rank_ == 0)
        for (std::size_t r = 0; r < ranks; ++r) {
          offsets[r] = static_cast<int>(total);
          counts[r] = static_cast<int>(sizes[r] > from ? std::min(piece, sizes[r] - from) : 0);
          total += static_cast<std::size_t>(counts[r]);
        }
      round.resize(total);
      const int mine_now = static_cast<int>(my_size > from ? std::min(piece, my_size - from) : 0);
      MPI_Gatherv(mine.data() + std::min<std::uint64_t>(from, my_size), mine_now, MPI_BYTE, round.data(), counts.data(),
                  offsets.data(), MPI_BYTE, 0, comm_);
      for (std::size_t r = 0; r < out.size(); ++r)
        std::copy(round.begin() + offsets[r], round.begin() + offsets[r] + counts[r], out[r].begin() + static_cast<std::ptrdiff_t>(from));
    }
    return out;
  }

  std::shared_ptr<RankTransport> first(int count) override {
    MPI_Comm part = MPI_COMM_NULL;
    MPI_Comm_split(comm_, rank_ < count ? 0 : MPI_UNDEFINED, rank_, &part);
    if (part == MPI_COMM_NULL) return nullptr;
    auto transport = std::make_shared<MpiTransport>(part, round_bytes_);  // duplicates it
    MPI_Comm_free(&part);
    return transport;
  }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::size_t round_bytes_;  // the most an all-gather moves in one Allgatherv
};

}  // namespace

std::shared_ptr<RankTransport> mpi_world_transport(std::size_t round_bytes) {
  return std::make_shared<MpiTransport>(MPI_COMM_WORLD, round_bytes > 0 ? std::min<std::size_t>(round_bytes, INT_MAX) : INT_MAX);
}

std::shared_ptr<RankTransport> mpi_group_transport(int group_size) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (group_size < 1 || size % group_size != 0)
    throw std::invalid_argument("mpi_group_transport: " + std::to_string(size) + " ranks are not groups of " +
                                std::to_string(group_size));
  MPI_Comm group = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, rank / group_size, rank, &group);
  auto transport = std::make_shared<MpiTransport>(group, INT_MAX);  // duplicates it
  MPI_Comm_free(&group);
  return transport;
}

}  // namespace vesph
