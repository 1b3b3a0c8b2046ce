// How long one cache line takes to travel between two CPUs: two threads,
// pinned, hand a counter back and forth through one shared line. Half the
// round trip is the cost of each miss on data another core just wrote, which
// is what bounds the 2-thread scaling of a small system (bench/README.md).
#include <pthread.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {
alignas(128) std::atomic<long> turn{0};

void pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}
} // namespace

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0, b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long n = 200000;
  std::thread other([&] {
    pin(b);
    for (long i = 0; i < n; ++i) {
      while (turn.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      turn.store(2 * i + 2, std::memory_order_release);
    }
  });
  pin(a);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    turn.store(2 * i + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  std::printf("cpu %d <-> cpu %d: round trip %.0f ns, one line transfer %.0f ns\n", a, b,
              s / double(n) * 1e9, s / double(n) * 0.5e9);
  return 0;
}
