#pragma once
// The processes of one run: the MPI world when started by mpirun (OMPI_COMM_WORLD_SIZE is set), else
// this process alone, so that a plain run never touches MPI.
#include <cstddef>

namespace mapsim {

class Ranks {
 public:
  Ranks();
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  int local_size() const { return local_size_; }  // ranks on this node
  bool mpi() const { return mpi_; }

  void barrier() const;
  double sum(double value) const;
  double max(double value) const;
  bool all(bool value) const;

 private:
  bool mpi_ = false;
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

}  // namespace mapsim
