// `mpirun -n K recoverdyn sweep ...`: the cases over K ranks (sweep_distributed.hpp). Only the
// main thread of each rank calls MPI (MPI_THREAD_FUNNELED). Rank 0 owns the counter of the next
// case: its own threads take single cases from it, and the other ranks ask for chunks (small
// towards the end so that the ranks finish together), compute them, and send each row back.
// Messages from one rank arrive in the order sent (MPI's non-overtaking rule), so a rank's last
// request comes after all its rows, and rank 0 writes every row in case order.
#include "generator/cli/sweep_distributed.hpp"

#include "generator/cli/sweep_output.hpp"
#include "generator/cli/sweep_pool.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <vector>

namespace recoverdyn::cli {

namespace {

constexpr int kRequest = 1, kChunk = 2, kRow = 3;
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

bool env(const char* name) { return std::getenv(name) != nullptr; }

// Rank 0: serves requests and rows between its own deliveries.
class Server {
 public:
  Server(int ranks, std::atomic<std::size_t>& next, std::size_t total, SweepOutput& out, SweepProgress& progress)
      : remaining_ranks_(ranks - 1), next_(next), total_(total), out_(out), progress_(progress) {}

  // Handles every waiting message; true while some rank still works.
  bool serve() {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      if (status.MPI_TAG == kRequest) {
        std::uint64_t unused = 0;
        MPI_Recv(&unused, 1, MPI_UINT64_T, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::uint64_t chunk[2] = {0, 0};
        const std::size_t left = total_ - std::min(total_, next_.load());
        const std::size_t size = std::max<std::size_t>(1, std::min<std::size_t>(32, left / (8 * (remaining_ranks_ + 1))));
        const std::size_t first = next_.fetch_add(size);
        if (first < total_) {
          chunk[0] = first;
          chunk[1] = std::min(size, total_ - first);
        } else {
          --remaining_ranks_;  // its last request: every row it sent is already in
        }
        MPI_Send(chunk, 2, MPI_UINT64_T, status.MPI_SOURCE, kChunk, MPI_COMM_WORLD);
      } else {
        int bytes = 0;
        MPI_Get_count(&status, MPI_CHAR, &bytes);
        std::vector<char> buffer(static_cast<std::size_t>(bytes));
        MPI_Recv(buffer.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kRow, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::uint64_t index = 0;
        std::copy(buffer.begin(), buffer.begin() + sizeof index, reinterpret_cast<char*>(&index));
        out_.add(static_cast<std::size_t>(index), std::string(buffer.begin() + sizeof index, buffer.end()));
        progress_.update(out_.next());
      }
    }
    return remaining_ranks_ > 0;
  }

 private:
  int remaining_ranks_;
  std::atomic<std::size_t>& next_;
  std::size_t total_;
  SweepOutput& out_;
  SweepProgress& progress_;
};

void work_for_rank0(const SweepSpec& spec, ExactVerdicts& verdicts, const SweepJob& job) {
  for (;;) {
    std::uint64_t request = 0, chunk[2] = {0, 0};
    MPI_Send(&request, 1, MPI_UINT64_T, 0, kRequest, MPI_COMM_WORLD);
    MPI_Recv(chunk, 2, MPI_UINT64_T, 0, kChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (chunk[1] == 0) return;
    std::atomic<std::size_t> next{static_cast<std::size_t>(chunk[0])};
    const std::size_t end = static_cast<std::size_t>(chunk[0] + chunk[1]);
    auto take = [&]() -> std::size_t {
      const std::size_t k = next.fetch_add(1);
      return k < end ? k : kNone;
    };
    run_case_pool(spec, verdicts, job.threads, take, [](std::size_t index, std::string row) {
      std::vector<char> buffer(sizeof(std::uint64_t) + row.size());
      const std::uint64_t i = index;
      std::copy(reinterpret_cast<const char*>(&i), reinterpret_cast<const char*>(&i) + sizeof i, buffer.begin());
      std::copy(row.begin(), row.end(), buffer.begin() + sizeof i);
      MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_CHAR, 0, kRow, MPI_COMM_WORLD);
    });
  }
}

}  // namespace

bool mpi_built() { return true; }

bool distributed_launch() {
  return env("OMPI_COMM_WORLD_SIZE") || env("PMI_SIZE") || env("PMI_RANK") || env("PMIX_RANK");
}

bool run_distributed_sweep(const SweepSpec& spec, ExactVerdicts& verdicts, const SweepJob& job) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (rank != 0) {
    work_for_rank0(spec, verdicts, job);
    MPI_Finalize();
    return false;
  }
  try {
    SweepOutput out(job.out_dir, job.header, case_count(spec), job.identity, job.resume);
    const std::size_t total = out.total();
    std::atomic<std::size_t> next{out.next()};
    SweepProgress progress(total, out.next(), job.quiet);
    Server server(ranks, next, total, out, progress);
    auto take = [&]() -> std::size_t {
      const std::size_t k = next.fetch_add(1);
      return k < total ? k : kNone;
    };
    run_case_pool(
        spec, verdicts, job.threads, take,
        [&](std::size_t index, std::string row) {
          out.add(index, std::move(row));
          progress.update(out.next());
        },
        [&] { return server.serve(); });
    progress.finish(out.next());
    out.finish();
  } catch (const std::exception& e) {
    // The other ranks wait for chunks that will never come: end the whole job.
    std::cerr << "recoverdyn: " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return true;
}

}  // namespace recoverdyn::cli
