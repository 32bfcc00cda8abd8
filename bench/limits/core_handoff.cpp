// What it costs this machine's two cores to hand data to each other (docs/performance.md, "Two
// threads share one memory").
//
// A step's phases each sweep arrays that another phase wrote; on two threads a block's data stays
// with its core only while every phase gives that block to the same thread. This program measures,
// with both threads pinned (CPU 0 and CPU 1):
//   latency   a cache line bounced between the two cores (one round trip, ns);
//   alone     one thread sweeping a buffer (read, add, write) again and again: its own cache;
//   handoff   the two threads sweeping the same buffer in turn: every sweep reads what the other
//             core wrote;
//   kept      both threads at once, each on its own half, every phase the same half;
//   swapped   both at once, the halves exchanged every phase (each phase reads the other's writes).
// Sweeps are reported as GB/s of bytes read (the same bytes are written), medians of the rounds.
//
//   core_handoff [rounds]
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

void PinTo(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0) {
    std::fprintf(stderr, "core_handoff: cannot pin a thread to CPU %d\n", cpu);
    std::exit(1);
  }
}

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Reads, adds to and writes back every double of [begin, end).
void Sweep(double* begin, double* end) {
  for (double* x = begin; x != end; ++x) *x += 1.0;
}

/// A reusable two-thread barrier by generation (spinning: the phases here are microseconds).
class Barrier {
 public:
  void Wait() {
    const unsigned generation = mGeneration.load(std::memory_order_acquire);
    if (mArrived.fetch_add(1, std::memory_order_acq_rel) == 1) {
      mArrived.store(0, std::memory_order_relaxed);
      mGeneration.fetch_add(1, std::memory_order_acq_rel);
      return;
    }
    while (mGeneration.load(std::memory_order_acquire) == generation) {
    }
  }

 private:
  alignas(64) std::atomic<int> mArrived{0};
  alignas(64) std::atomic<unsigned> mGeneration{0};
};

double PingPongNs(int trips) {
  alignas(64) std::atomic<int> ball{0};
  std::thread other([&] {
    PinTo(1);
    for (int k = 0; k < trips; ++k) {
      while (ball.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      ball.store(2 * k + 2, std::memory_order_release);
    }
  });
  PinTo(0);
  const auto start = Clock::now();
  for (int k = 0; k < trips; ++k) {
    ball.store(2 * k + 1, std::memory_order_release);
    while (ball.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const double s = Seconds(start, Clock::now());
  other.join();
  return 1e9 * s / trips;
}

/// GB/s (bytes read) of `phases` sweeps of `count` doubles: one thread alone, or the two in turn.
double OneAtATime(std::vector<double>& buffer, int phases, bool inTurn) {
  double* const begin = buffer.data();
  double* const end = begin + buffer.size();
  Barrier barrier;
  std::atomic<int> turn{0};
  std::thread other([&] {
    PinTo(1);
    barrier.Wait();
    if (!inTurn) return;
    for (int p = 1; p < phases; p += 2) {
      while (turn.load(std::memory_order_acquire) != p) {
      }
      Sweep(begin, end);
      turn.store(p + 1, std::memory_order_release);
    }
  });
  PinTo(0);
  barrier.Wait();
  const auto start = Clock::now();
  for (int p = 0; p < phases; ++p) {
    if (inTurn && p % 2 == 1) {
      turn.store(p, std::memory_order_release);
      while (turn.load(std::memory_order_acquire) != p + 1) {
      }
      continue;
    }
    Sweep(begin, end);
  }
  const double seconds = Seconds(start, Clock::now());
  other.join();
  return 8e-9 * static_cast<double>(buffer.size()) * phases / seconds;
}

/// GB/s (bytes read, both threads) of `phases` phases, each thread sweeping a half at once; the
/// halves kept by their thread or exchanged every phase.
double BothAtOnce(std::vector<double>& buffer, int phases, bool swapped) {
  double* const begin = buffer.data();
  double* const middle = begin + buffer.size() / 2;
  double* const end = begin + buffer.size();
  Barrier barrier;
  auto work = [&](int thread) {
    for (int p = 0; p < phases; ++p) {
      const int half = swapped ? (thread + p) % 2 : thread;
      if (half == 0) Sweep(begin, middle);
      else Sweep(middle, end);
      barrier.Wait();
    }
  };
  std::thread other([&] {
    PinTo(1);
    barrier.Wait();
    work(1);
  });
  PinTo(0);
  barrier.Wait();
  const auto start = Clock::now();
  work(0);
  const double seconds = Seconds(start, Clock::now());
  other.join();
  return 8e-9 * static_cast<double>(buffer.size()) * phases / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 7;
  std::vector<double> trips;
  for (int r = 0; r < rounds; ++r) trips.push_back(PingPongNs(200000));
  std::printf("cache line round trip between CPU 0 and CPU 1: %.0f ns (median of %d)\n", Median(trips), rounds);
  std::printf("%10s %10s %10s %10s %10s   GB/s read, median of %d rounds\n", "bytes", "alone", "handoff", "kept",
              "swapped", rounds);
  for (std::size_t bytes : {std::size_t(256) << 10, std::size_t(1) << 20, std::size_t(4) << 20, std::size_t(16) << 20,
                            std::size_t(64) << 20}) {
    std::vector<double> buffer(bytes / sizeof(double), 0.0);
    const int phases = static_cast<int>(std::max<std::size_t>(20, (std::size_t(2) << 30) / bytes));
    std::vector<double> alone, handoff, kept, swapped;
    for (int r = 0; r < rounds; ++r) {
      alone.push_back(OneAtATime(buffer, phases, false));
      handoff.push_back(OneAtATime(buffer, phases, true));
      kept.push_back(BothAtOnce(buffer, phases, false));
      swapped.push_back(BothAtOnce(buffer, phases, true));
    }
    std::printf("%10zu %10.1f %10.1f %10.1f %10.1f\n", bytes, Median(alone), Median(handoff), Median(kept),
                Median(swapped));
  }
  return 0;
}
