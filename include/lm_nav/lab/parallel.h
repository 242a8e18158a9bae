// The batches' one worker pool: items handed out in turn to a fixed number of threads, results
// placed by index, so that what a batch gives does not depend on how many threads ran it.
#ifndef LM_NAV_LAB_PARALLEL_H
#define LM_NAV_LAB_PARALLEL_H

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lm_nav
{
namespace lab
{
/// Calls work(i, state) for every i in [0, count) on `jobs` threads (the caller's among them), each
/// thread with a State of its own (scratch it reuses from one item to the next). After each item,
/// progress(done, count) under a lock. The first exception stops the handing out and is rethrown
/// once every thread has stopped.
template <typename State, typename Work>
void parallelFor(size_t count, int jobs, Work work, const std::function<void(size_t, size_t)>& progress = {})
{
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::mutex lock;
  std::exception_ptr failure;
  auto worker = [&]
  {
    State state;
    for (size_t i = next++; i < count; i = next++)
    {
      try
      {
        work(i, state);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> guard(lock);
        if (!failure)
          failure = std::current_exception();
        next = count;
        return;
      }
      const size_t n = ++done;
      if (progress)
      {
        std::lock_guard<std::mutex> guard(lock);
        progress(n, count);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j)
    threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
}

}  // namespace lab
}  // namespace lm_nav

#endif  // LM_NAV_LAB_PARALLEL_H
