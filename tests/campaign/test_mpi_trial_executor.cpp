// The MPI exchange itself runs in the cli_mpi_campaign test (mpirun -np 2); here, the chunks.
#include <gtest/gtest.h>

#include "campaign/mpi_trial_executor.hpp"

namespace handover {
namespace {

TEST(ChunkSize, IsAShareOfWhatIsLeftWeightedByThreads) {
  // Two ranks of one thread: a quarter of what is left, rounded up.
  EXPECT_EQ(chunk_size(40, 1, 2), 10u);
  EXPECT_EQ(chunk_size(30, 1, 2), 8u);
  // A rank with 4 of 6 threads gets 4 / 12 of what is left.
  EXPECT_EQ(chunk_size(120, 4, 6), 40u);
  EXPECT_EQ(chunk_size(120, 1, 6), 10u);
  // Never more than the cap per thread, however much is left.
  EXPECT_EQ(chunk_size(1000, 1, 2), kMaxChunkTrialsPerThread);
  EXPECT_EQ(chunk_size(1000000, 4, 6), 4 * kMaxChunkTrialsPerThread);
  // At the end: one trial per thread, never more than is left.
  EXPECT_EQ(chunk_size(3, 4, 6), 3u);
  EXPECT_EQ(chunk_size(10, 4, 6), 4u);
  EXPECT_EQ(chunk_size(0, 1, 2), 0u);
}

TEST(ChunkSize, HandsOutABatchInFewShrinkingChunks) {
  // Two ranks of 1 and 3 threads asking in turn: every trial handed out once, chunks never
  // growing for a rank, and far fewer chunks than trials (at the cap, 16 trials per thread).
  const uint64_t trials = 10000;
  uint64_t left = trials;
  uint64_t handed_out = 0;
  int chunks = 0;
  uint64_t previous[2] = {trials, trials};
  for (int rank = 0; left > 0; rank = 1 - rank, ++chunks) {
    const uint64_t size = chunk_size(left, rank == 0 ? 1 : 3, 4);
    ASSERT_GT(size, 0u);
    EXPECT_LE(size, previous[rank]);
    previous[rank] = size;
    left -= size;
    handed_out += size;
  }
  EXPECT_EQ(handed_out, trials);
  EXPECT_LT(chunks, static_cast<int>(trials / 20));
  EXPECT_EQ(previous[0], 1u);  // the 1-thread rank ends on single trials
}

}  // namespace
}  // namespace handover
