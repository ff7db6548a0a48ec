#include "parallel/Communicator.hpp"

#include "core/Error.hpp"
#include "parallel/MPIEnvironment.hpp"

#include <mpi.h>

#include <exception>
#include <limits>
#include <numeric>
#include <utility>

namespace mps::parallel {

namespace {

template <class T> T reduce(bool mpi, T value, MPI_Datatype type, MPI_Op op)
{
    if (!mpi) return value;
    T result{};
    MPI_Allreduce(&value, &result, 1, type, op, MPI_COMM_WORLD);
    return result;
}

/// Element by element (in place in values); every rank passes as many values.
template <class T> std::vector<T> reduceEach(bool mpi, std::vector<T> values, MPI_Datatype type,
                                             MPI_Op op)
{
    if (!mpi || values.empty()) return values;
    if (values.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw FatalError("a reduction of " + std::to_string(values.size()) +
                         " values is larger than MPI's int counts allow");
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), type, op,
                  MPI_COMM_WORLD);
    return values;
}

/// Displacements of a list of counts (MPI's v-collectives take int counts).
std::vector<int> offsets(const std::vector<int>& counts)
{
    std::vector<int> displacement(counts.size(), 0);
    std::exclusive_scan(counts.begin(), counts.end(), displacement.begin(), 0);
    return displacement;
}

int byteCount(std::size_t bytes)
{
    if (bytes > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw FatalError("an MPI message of " + std::to_string(bytes) +
                         " bytes is larger than MPI's int counts allow");
    return static_cast<int>(bytes);
}

} // namespace

Communicator Communicator::world()
{
    const MPIEnvironment& environment = MPIEnvironment::instance();
    return Communicator(true, environment.rank(), environment.size());
}

scalar Communicator::sum(scalar v) const
{
    return reduce(mpi_, v, MPI_DOUBLE, MPI_SUM);
}
label Communicator::sum(label v) const
{
    return reduce(mpi_, v, MPI_INT64_T, MPI_SUM);
}
scalar Communicator::max(scalar v) const
{
    return reduce(mpi_, v, MPI_DOUBLE, MPI_MAX);
}
label Communicator::max(label v) const
{
    return reduce(mpi_, v, MPI_INT64_T, MPI_MAX);
}
scalar Communicator::min(scalar v) const
{
    return reduce(mpi_, v, MPI_DOUBLE, MPI_MIN);
}
label Communicator::min(label v) const
{
    return reduce(mpi_, v, MPI_INT64_T, MPI_MIN);
}

std::vector<scalar> Communicator::sum(std::vector<scalar> values) const
{
    return reduceEach(mpi_, std::move(values), MPI_DOUBLE, MPI_SUM);
}
std::vector<label> Communicator::sum(std::vector<label> values) const
{
    return reduceEach(mpi_, std::move(values), MPI_INT64_T, MPI_SUM);
}
std::vector<scalar> Communicator::max(std::vector<scalar> values) const
{
    return reduceEach(mpi_, std::move(values), MPI_DOUBLE, MPI_MAX);
}

std::vector<std::vector<char>>
Communicator::exchange(const std::vector<std::vector<char>>& send) const
{
    if (static_cast<int>(send.size()) != size_)
        throw FatalError("Communicator::exchange: " + std::to_string(send.size()) +
                         " buffers for " + std::to_string(size_) + " ranks");
    if (!mpi_) return send;
    // the sizes first (one int per pair of ranks), then the bytes in one all-to-all
    std::vector<int> sendCount(size_), receiveCount(size_);
    for (int q = 0; q < size_; ++q)
        sendCount[q] = byteCount(send[q].size());
    MPI_Alltoall(sendCount.data(), 1, MPI_INT, receiveCount.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> sendOffset = offsets(sendCount), receiveOffset = offsets(receiveCount);
    std::vector<char> sendBytes(byteCount(static_cast<std::size_t>(sendOffset.back()) +
                                          static_cast<std::size_t>(sendCount.back())));
    for (int q = 0; q < size_; ++q)
        std::copy(send[q].begin(), send[q].end(), sendBytes.begin() + sendOffset[q]);
    std::vector<char> receiveBytes(static_cast<std::size_t>(receiveOffset.back()) +
                                   static_cast<std::size_t>(receiveCount.back()));
    MPI_Alltoallv(sendBytes.data(), sendCount.data(), sendOffset.data(), MPI_BYTE,
                  receiveBytes.data(), receiveCount.data(), receiveOffset.data(), MPI_BYTE,
                  MPI_COMM_WORLD);
    std::vector<std::vector<char>> received(size_);
    for (int q = 0; q < size_; ++q)
        received[q].assign(receiveBytes.begin() + receiveOffset[q],
                           receiveBytes.begin() + receiveOffset[q] + receiveCount[q]);
    return received;
}

std::vector<char> Communicator::allGatherBytes(const std::vector<char>& bytes) const
{
    if (!mpi_) return bytes;
    const int count = byteCount(bytes.size());
    std::vector<int> counts(size_);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    const std::vector<int> offset = offsets(counts);
    std::vector<char> all(static_cast<std::size_t>(offset.back()) +
                          static_cast<std::size_t>(counts.back()));
    MPI_Allgatherv(bytes.data(), count, MPI_BYTE, all.data(), counts.data(), offset.data(),
                   MPI_BYTE, MPI_COMM_WORLD);
    return all;
}

int Communicator::abort(int status) const
{
    if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, status);
    return status;
}

void agreeOnErrors(const Communicator& comm, const std::function<void()>& body)
{
    std::exception_ptr error;
    try
    {
        body();
    }
    catch (const FatalError&)
    {
        error = std::current_exception();
    }
    const label failing = comm.min(error ? label(comm.rank()) : label(comm.size()));
    if (error) std::rethrow_exception(error);
    if (failing < comm.size())
        throw FatalError("stopped: rank " + std::to_string(failing) +
                         " failed (its error is printed above)");
}

void Communicator::barrier() const
{
    if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

} // namespace mps::parallel
