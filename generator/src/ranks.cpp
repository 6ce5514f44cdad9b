#include "ranks.hpp"

#include <mpi.h>

#include <cstdlib>
#include <exception>
#include <string>

namespace mapsim {

Ranks::Ranks() {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE")) return;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE"))
    local_size_ = std::max(1, std::atoi(local));
}

Ranks::~Ranks() {
  // After an error this rank leaves without MPI_Finalize: mpirun then stops the other ranks, which
  // would otherwise wait for it forever.
  if (mpi_ && std::uncaught_exceptions() == 0) MPI_Finalize();
}

void Ranks::barrier() const {
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

double Ranks::sum(double value) const {
  double out = value;
  if (mpi_) MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

double Ranks::max(double value) const {
  double out = value;
  if (mpi_) MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

bool Ranks::all(bool value) const {
  int in = value ? 1 : 0, out = in;
  if (mpi_) MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return out == 1;
}

}  // namespace mapsim
