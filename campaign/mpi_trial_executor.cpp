#include "campaign/mpi_trial_executor.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace handover {
namespace {

// Rank 0 to a worker: a chunk of trial indices, or stop. A worker to rank 0: the chunk's trial
// records, one JSON line each, or the error of a trial that threw; either asks for more.
enum Tag : int { kChunk = 1, kStop = 2, kRecords = 3, kFailed = 4 };

// How long a rank with nothing to do sleeps between looks for a message. OpenMPI's blocking
// calls busy-poll, which on a shared machine would take a core from the trials.
constexpr std::chrono::microseconds kPollInterval{500};

// The trial indices of one batch not yet handed out, taken from both of rank 0's threads.
class ChunkDispenser {
 public:
  ChunkDispenser(const std::vector<uint64_t>& indices, int total_threads)
      : indices_(indices), total_threads_(total_threads) {}

  // Empty once everything is handed out or after stop().
  std::vector<uint64_t> take(int threads) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const uint64_t size = chunk_size(indices_.size() - next_, threads, total_threads_);
    std::vector<uint64_t> chunk(indices_.begin() + static_cast<ptrdiff_t>(next_),
                                indices_.begin() + static_cast<ptrdiff_t>(next_ + size));
    next_ += size;
    return chunk;
  }

  void stop() {
    const std::lock_guard<std::mutex> lock(mutex_);
    next_ = indices_.size();
  }

 private:
  std::mutex mutex_;
  std::vector<uint64_t> indices_;
  int total_threads_;
  size_t next_ = 0;
};

std::optional<MPI_Status> poll_message(int source) {
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return std::nullopt;
  return status;
}

MPI_Status wait_for_message(int source) {
  while (true) {
    if (const auto status = poll_message(source)) return *status;
    std::this_thread::sleep_for(kPollInterval);
  }
}

std::string receive_text(const MPI_Status& status) {
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string text(static_cast<size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

void send_text(const std::string& text, int destination, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, destination, tag, MPI_COMM_WORLD);
}

std::vector<uint64_t> receive_indices(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_UINT64_T, &count);
  std::vector<uint64_t> indices(static_cast<size_t>(count));
  MPI_Recv(indices.data(), count, MPI_UINT64_T, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return indices;
}

void send_indices(const std::vector<uint64_t>& indices, int destination, Tag tag) {
  MPI_Send(indices.data(), static_cast<int>(indices.size()), MPI_UINT64_T, destination, tag,
           MPI_COMM_WORLD);
}

void hand_over_records(const std::string& lines, const TrialExecutor::Finished& finished) {
  for (size_t start = 0; start < lines.size();) {
    const size_t end = lines.find('\n', start);
    finished(trial_record_from_json(nlohmann::json::parse(lines.substr(start, end - start))));
    start = end + 1;
  }
}

}  // namespace

uint64_t chunk_size(uint64_t left, int threads, int total_threads) {
  const uint64_t share = static_cast<uint64_t>(threads);
  const uint64_t divisor = 2 * static_cast<uint64_t>(total_threads);
  const uint64_t guided = std::max(share, (left * share + divisor - 1) / divisor);
  return std::min({left, guided, kMaxChunkTrialsPerThread * share});
}

MpiTrialExecutor::MpiTrialExecutor(ThreadTrialExecutor& local)
    : local_(local), local_threads_(local.threads()) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<int> threads(static_cast<size_t>(size));
  MPI_Gather(&local_threads_, 1, MPI_INT, threads.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  total_threads_ = local_threads_;
  for (int rank = 1; rank < size; ++rank) {
    workers_.push_back({rank, threads[static_cast<size_t>(rank)]});
    total_threads_ += threads[static_cast<size_t>(rank)];
  }
}

MpiTrialExecutor::~MpiTrialExecutor() {
  for (Worker& worker : workers_) {
    if (worker.busy) receive_text(wait_for_message(worker.rank));
    send_indices({}, worker.rank, kStop);
  }
}

void MpiTrialExecutor::run(const std::vector<uint64_t>& indices, const Finished& finished) {
  ChunkDispenser dispenser(indices, total_threads_);
  // Rank 0's own share, on its own threads, while this thread serves the other ranks.
  std::future<void> own = std::async(std::launch::async, [&] {
    try {
      for (auto chunk = dispenser.take(local_threads_); !chunk.empty();
           chunk = dispenser.take(local_threads_)) {
        local_.run(chunk, finished);
      }
    } catch (...) {
      dispenser.stop();
      throw;
    }
  });
  std::optional<std::string> failure;
  try {
    while (true) {
      for (Worker& worker : workers_) {
        if (worker.busy) continue;
        const std::vector<uint64_t> chunk = dispenser.take(worker.threads);
        if (chunk.empty()) continue;
        send_indices(chunk, worker.rank, kChunk);
        worker.busy = true;
      }
      const bool any_busy =
          std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.busy; });
      if (!any_busy && own.wait_for(std::chrono::seconds(0)) == std::future_status::ready) break;
      const std::optional<MPI_Status> status = poll_message(MPI_ANY_SOURCE);
      if (!status) {
        std::this_thread::sleep_for(kPollInterval);
        continue;
      }
      workers_[static_cast<size_t>(status->MPI_SOURCE - 1)].busy = false;
      const std::string text = receive_text(*status);
      if (status->MPI_TAG == kRecords) {
        hand_over_records(text, finished);
      } else {
        if (!failure) failure = text;
        dispenser.stop();
      }
    }
  } catch (...) {
    dispenser.stop();
    throw;
  }
  own.get();  // rethrows a trial's error on this rank
  if (failure) throw std::runtime_error(*failure);
}

void serve_trials(ThreadTrialExecutor& local) {
  int threads = local.threads();
  MPI_Gather(&threads, 1, MPI_INT, nullptr, 0, MPI_INT, 0, MPI_COMM_WORLD);
  while (true) {
    const MPI_Status status = wait_for_message(0);
    const std::vector<uint64_t> chunk = receive_indices(status);
    if (status.MPI_TAG == kStop) return;
    std::mutex mutex;
    std::string lines;
    try {
      local.run(chunk, [&](TrialRecord record) {
        const std::string line = to_json(record).dump() + '\n';
        const std::lock_guard<std::mutex> lock(mutex);
        lines += line;
      });
    } catch (const std::exception& error) {
      send_text(error.what(), 0, kFailed);
      continue;
    }
    send_text(lines, 0, kRecords);
  }
}

}  // namespace handover
