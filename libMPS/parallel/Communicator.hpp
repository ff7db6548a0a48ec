#pragma once
// The few collectives a decomposed run needs, behind one class so that the solver reads like
// the algorithm and only parallel/ includes mpi.h. A default-constructed Communicator is one
// process without MPI (the serial path: nothing of MPI is started); world() is MPI_COMM_WORLD.

#include "core/Types.hpp"

#include <cstring>
#include <functional>
#include <type_traits>
#include <vector>

namespace mps::parallel {

/// Reductions, gathers and the all-to-all exchange of byte buffers over a set of ranks.
class Communicator
{
public:
    /// One rank, no MPI.
    Communicator() = default;
    /// Every rank of the run (MPI_COMM_WORLD); starts MPI if it is not running.
    static Communicator world();

    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Rank 0: the one that prints the log and writes the serial-format output.
    bool master() const { return rank_ == 0; }

    scalar sum(scalar value) const;
    label sum(label value) const;
    scalar max(scalar value) const;
    label max(label value) const;
    scalar min(scalar value) const;
    label min(label value) const;
    /// Element by element over the ranks (every rank passes as many values): partial results
    /// of several quantities in one collective.
    std::vector<scalar> sum(std::vector<scalar> values) const;
    std::vector<label> sum(std::vector<label> values) const;
    std::vector<scalar> max(std::vector<scalar> values) const;

    /// send[q] goes to rank q (send has size() buffers, send[rank()] is returned to itself);
    /// returns received, received[q] being what rank q sent to this one.
    std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send) const;

    /// Every rank's values, concatenated in rank order, on every rank.
    template <class T> std::vector<T> allGather(const std::vector<T>& values) const
    {
        static_assert(std::is_trivially_copyable_v<T>);
        std::vector<char> bytes(values.size() * sizeof(T));
        if (!bytes.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
        const std::vector<char> all = allGatherBytes(bytes);
        std::vector<T> out(all.size() / sizeof(T));
        if (!all.empty()) std::memcpy(out.data(), all.data(), all.size());
        return out;
    }

    void barrier() const;
    /// End every rank of the run at once with status (MPI_Abort): for an error on one rank
    /// while the others wait in a collective. Returns status without MPI.
    int abort(int status) const;

private:
    Communicator(bool mpi, int rank, int size) : mpi_(mpi), rank_(rank), size_(size) {}
    std::vector<char> allGatherBytes(const std::vector<char>& bytes) const;

    bool mpi_ = false;
    int rank_ = 0;
    int size_ = 1;
};

/// Run body on every rank of comm; if it throws a FatalError on any rank, every rank throws:
/// that rank its own error, the others one naming it. For work done on some ranks only (rank
/// 0's output) or whose errors depend on a rank's particles, so that no rank is left waiting
/// in a collective.
void agreeOnErrors(const Communicator& comm, const std::function<void()>& body);

} // namespace mps::parallel
