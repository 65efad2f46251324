// Collective error handling for the LIGGGHTS styles: every rank runs a check, and all
// ranks learn the lowest failing rank's message, so that rank 0 prints one ERROR line through
// error->all and every rank exits cleanly (error->one would abort the job from one rank).
#pragma once
#include <mpi.h>

#include <functional>
#include <string>
#include <vector>

namespace lsgrain {

/// Runs `check` on every rank of `comm`; returns "" when it threw nowhere, else the message of
/// the lowest rank where it threw (std::exception::what()), on every rank.
std::string firstFailure(MPI_Comm comm, const std::function<void()>& check);

/// Every rank's `local` values, concatenated in rank order, on every rank of `comm`.
std::vector<double> allGather(MPI_Comm comm, const std::vector<double>& local);

/// Rank 0's strings on every rank of `comm`.
void broadcastStrings(MPI_Comm comm, std::vector<std::string>& strings);

}  // namespace lsgrain
