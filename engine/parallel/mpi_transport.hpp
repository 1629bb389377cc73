#pragma once
// The ranks of an MPI communicator as a RankTransport (built with VESPH_MPI only); the
// header needs no mpi.h. Parts of it (RankTransport::first) are made from the world's.
#include <cstddef>
#include <memory>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

// MPI_COMM_WORLD; MPI must be initialised (MPI_THREAD_FUNNELED is enough: only the
// calling thread communicates, the TBB workers never do). round_bytes: the most one
// all-gather round moves (0: MPI's int limit, 2 GiB; tests set it small to split them).
[[nodiscard]] std::shared_ptr<RankTransport> mpi_world_transport(std::size_t round_bytes = 0);

// Collective over MPI_COMM_WORLD: the world cut into consecutive groups of `group_size`
// ranks (world ranks [g·group_size, (g+1)·group_size)), this rank's group as a transport.
// The world's size must be a multiple of group_size.
[[nodiscard]] std::shared_ptr<RankTransport> mpi_group_transport(int group_size);

}  // namespace vesph
