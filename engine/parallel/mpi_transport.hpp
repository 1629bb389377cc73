#pragma once
// The ranks of an MPI communicator as a RankTransport (built with VESPH_MPI only). The
// header needs no mpi.h: the communicator is handed over by address.
#include <cstddef>
#include <memory>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

// MPI_COMM_WORLD; MPI must be initialised (MPI_THREAD_FUNNELED is enough: only the
// calling thread communicates, the TBB workers never do). round_bytes: the most one
// all-gather round moves (0: MPI's int limit, 2 GiB; tests set it small to split them).
[[nodiscard]] std::shared_ptr<RankTransport> mpi_world_transport(std::size_t round_bytes = 0);
// The communicator `*mpi_comm` (an MPI_Comm), duplicated, so that the run's messages
// cannot meet anyone else's on it.
[[nodiscard]] std::shared_ptr<RankTransport> mpi_transport_of(const void* mpi_comm);

}  // namespace vesph
