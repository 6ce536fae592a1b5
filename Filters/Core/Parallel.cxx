#include "Parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mesh2fab
{

bool parallelFor(int count,
  const std::function<void(int)>& body,
  const ProgressRange& progress,
  int threads)
{
  if (count <= 0)
  {
    return progress.report(1.0);
  }
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  threads = std::min(threads, count);
  std::atomic<int> next{ 0 };
  std::atomic<int> done{ 0 };
  std::atomic<bool> stop{ false };
  std::exception_ptr failure;
  std::mutex failureMutex;
  // Runs item i; an exception stops every thread and is rethrown by the caller.
  auto runItem = [&](int i)
  {
    try
    {
      body(i);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
      stop = true;
    }
    ++done;
  };
  auto work = [&]()
  {
    for (int i = next++; i < count && !stop; i = next++)
    {
      runItem(i);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
  {
    workers.emplace_back(work);
  }
  // The calling thread works too, reporting progress between its items.
  bool aborted = false;
  for (int i = next++; i < count && !stop; i = next++)
  {
    runItem(i);
    if (!progress.report(static_cast<double>(done) / count))
    {
      aborted = true;
      stop = true;
    }
  }
  for (auto& worker : workers)
  {
    worker.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  return !aborted && progress.report(1.0);
}

} // namespace mesh2fab
