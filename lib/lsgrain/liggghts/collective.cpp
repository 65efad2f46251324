#include "lsgrain/liggghts/collective.h"

#include <exception>

namespace lsgrain {
namespace {

void broadcastString(MPI_Comm comm, std::string& s, int root)
{
    int n = int(s.size());
    MPI_Bcast(&n, 1, MPI_INT, root, comm);
    s.resize(std::size_t(n));
    if (n > 0) MPI_Bcast(&s[0], n, MPI_CHAR, root, comm);
}

}  // namespace

std::string firstFailure(MPI_Comm comm, const std::function<void()>& check)
{
    std::string message;
    bool failed = false;
    try {
        check();
    } catch (const std::exception& e) {
        message = e.what(), failed = true;
    } catch (...) {
        message = "unknown error", failed = true;
    }
    int me = 0, size = 1;
    MPI_Comm_rank(comm, &me);
    MPI_Comm_size(comm, &size);
    int mine = failed ? me : size, first = size;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
    if (first == size) return "";
    broadcastString(comm, message, first);
    return message;
}

void broadcastStrings(MPI_Comm comm, std::vector<std::string>& strings)
{
    int n = int(strings.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, comm);
    strings.resize(std::size_t(n));
    for (auto& s : strings) broadcastString(comm, s, 0);
}

std::vector<double> allGather(MPI_Comm comm, const std::vector<double>& local)
{
    int size = 1;
    MPI_Comm_size(comm, &size);
    const int n = int(local.size());
    std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    int total = 0;
    for (int r = 0; r < size; ++r) offsets[std::size_t(r)] = total, total += counts[std::size_t(r)];
    std::vector<double> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
    return all;
}

}  // namespace lsgrain
