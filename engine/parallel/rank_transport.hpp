#pragma once
// What a run decomposed over ranks needs from the processes it runs on: byte buffers
// exchanged with a few peers, and an all-gather in rank order. Every reduction is built
// on the all-gather and summed in rank order, so that every rank gets the same bits and a
// fixed rank count gives the same bits run after run. The engine knows nothing of MPI:
// parallel/mpi_transport.hpp implements this over a communicator.
#include <cstddef>
#include <memory>
#include <vector>

namespace vesph {

class RankTransport {
 public:
  using Buffer = std::vector<std::byte>;
  virtual ~RankTransport() = default;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int size() const = 0;
  // Sends outgoing[k] to peers[k] and returns what peers[k] sent this rank, for every k.
  // Each peer is listed once, and lists this rank in its own call.
  virtual std::vector<Buffer> exchange(const std::vector<int>& peers, const std::vector<Buffer>& outgoing) = 0;
  // Every rank's `mine`, in rank order.
  virtual std::vector<Buffer> all_gather(const Buffer& mine) = 0;
  // The same on rank 0 alone (the others get nothing): for what only rank 0 writes.
  virtual std::vector<Buffer> gather_to_first(const Buffer& mine) = 0;
  // Collective: ranks [0, count) as a transport of their own, on those ranks; null on the
  // others (a run that fits fewer ranks, such as a thin matrix companion).
  virtual std::shared_ptr<RankTransport> first(int count) = 0;
};

}  // namespace vesph
