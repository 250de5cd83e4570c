#pragma once
// Errors that must stop every rank of a communicator together: each rank passes its own error
// (empty if none); if any rank has one, all throw the message of the lowest failing rank.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace fe2dem::coupling
{
  inline void throw_on_any_rank(const std::string &error, MPI_Comm comm)
  {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    int mine = error.empty() ? size : rank, first = size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
    if (first == size)
      return;
    unsigned long n = error.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, first, comm);
    std::string message = error;
    message.resize(n);
    MPI_Bcast(message.data(), int(n), MPI_CHAR, first, comm);
    throw std::runtime_error(message);
  }
} // namespace fe2dem::coupling
