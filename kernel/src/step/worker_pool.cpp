#include "step/worker_pool.h"

#include <chrono>
#include <thread>

namespace dem {

namespace {

/// Blocks of `threads` threads: thread t runs blocks t, t + threads, ...
inline bool Owns(int thread, int threads, int block) { return block % threads == thread; }

/// Polls `done` for up to cSpin before the caller sleeps on a futex. The phases of a step are
/// tens of microseconds to milliseconds apart and a futex wake-up costs about as much on a VM,
/// so a short spin (a few microseconds) made a sleeping thread the common case. Between polls the
/// thread yields its core: when the threads outnumber the free cores (another run beside this one,
/// a CPU set of one core) the thread it waits for may be queued behind it, and a pure spin would
/// hold every barrier for the whole cSpin; with a core each, the yield returns at once.
constexpr auto cSpin = std::chrono::microseconds(200);
template <class Done>
inline void SpinUntil(Done&& done) {
  const auto until = std::chrono::steady_clock::now() + cSpin;
  for (;;) {
    for (int k = 0; k < 256; ++k)
      if (done()) return;
    if (std::chrono::steady_clock::now() > until) return;
    std::this_thread::yield();
  }
}

}  // namespace

void WorkerPool::Start(int threads) {
  mThreads = threads < 1 ? 1 : (threads > cWorkBlocks ? cWorkBlocks : threads);
  for (int w = 0; w + 1 < mThreads; ++w) mWorkers[w] = std::thread([this, w] { WorkerLoop(w + 1); });
}

WorkerPool::~WorkerPool() {
  mStop.store(true);
  mGeneration.fetch_add(1);
  mGeneration.notify_all();
  for (int w = 0; w + 1 < mThreads; ++w)
    if (mWorkers[w].joinable()) mWorkers[w].join();
}

void WorkerPool::Run(WorldImpl& world, EStage stage) {
  if (mThreads == 1) {
    for (int block = 0; block < cWorkBlocks; ++block) RunStageBlock(world, stage, block);
    return;
  }
  mWorld = &world;
  mStage = stage;
  mPending.store(mThreads - 1);
  mGeneration.fetch_add(1, std::memory_order_release);
  mGeneration.notify_all();
  for (int block = 0; block < cWorkBlocks; ++block)
    if (Owns(0, mThreads, block)) RunStageBlock(world, stage, block);
  SpinUntil([&] { return mPending.load(std::memory_order_acquire) == 0; });
  for (int left = mPending.load(std::memory_order_acquire); left != 0; left = mPending.load(std::memory_order_acquire))
    mPending.wait(left);
}

void WorkerPool::WorkerLoop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    SpinUntil([&] { return mGeneration.load(std::memory_order_acquire) != seen; });
    mGeneration.wait(seen, std::memory_order_acquire);
    seen = mGeneration.load(std::memory_order_acquire);
    if (mStop.load()) return;
    for (int block = 0; block < cWorkBlocks; ++block)
      if (Owns(worker, mThreads, block)) RunStageBlock(*mWorld, mStage, block);
    if (mPending.fetch_sub(1, std::memory_order_acq_rel) == 1) mPending.notify_one();
  }
}

}  // namespace dem
