#pragma once
/// A fixed set of worker threads, started once when a world is created, that run one stage of a
/// world (stage.h) over a fixed number of work blocks and wait for all of them. The blocks, not the threads, define
/// the partition of the work: with one thread the caller runs every block itself, in order, so
/// a world gives the same bits on any thread count. Run() never allocates.

#include <atomic>
#include <cstdint>
#include <thread>

#include "step/stage.h"

namespace dem {

/// Work blocks of every parallel phase (the sphere store and the pair list are split in this many
/// parts); more threads than blocks would idle.
inline constexpr int cWorkBlocks = 2;

class WorkerPool {
 public:
  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

  /// Starts threads - 1 workers (threads is clamped to [1, cWorkBlocks]).
  void Start(int threads);
  int Threads() const { return mThreads; }

  /// Runs parallel stage `stage` of `world` on every block (RunStageBlock) and returns when all
  /// are done: the stage's barrier.
  void Run(WorldImpl& world, EStage stage);

 private:
  void WorkerLoop(int worker);

  int mThreads = 1;
  std::thread mWorkers[cWorkBlocks - 1];
  WorldImpl* mWorld = nullptr;
  EStage mStage = EStage::SphereKickDrift;
  std::atomic<std::uint64_t> mGeneration{0};
  std::atomic<int> mPending{0};
  std::atomic<bool> mStop{false};
};

}  // namespace dem
