#pragma once
// The ranks of an MPI communicator as a RankTransport (built with VESPH_MPI only). The
// header needs no mpi.h: the communicator is handed over by address.
#include <memory>

#include "engine/parallel/rank_transport.hpp"

namespace vesph {

// MPI_COMM_WORLD; MPI must be initialised (MPI_THREAD_FUNNELED is enough: only the
// calling thread communicates, the TBB workers never do).
[[nodiscard]] std::shared_ptr<RankTransport> mpi_world_transport();
// The communicator `*mpi_comm` (an MPI_Comm), duplicated, so that the run's messages
// cannot meet anyone else's on it.
[[nodiscard]] std::shared_ptr<RankTransport> mpi_transport_of(const void* mpi_comm);

}  // namespace vesph
