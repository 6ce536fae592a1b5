// A small parallel loop for the per-part and per-pair work of the algorithms.
#pragma once

#include "Status.h"

#include <functional>

namespace mesh2fab
{

// Runs body(i) for every i in [0, count) on up to `threads` threads (0: one per
// core). Items may run in any order, so body(i) must write only what belongs to
// item i. Only the calling thread reports progress (done / count) and asks
// whether to abort, so callbacks need not be thread-safe. Returns false when
// aborted; an exception thrown by body is rethrown here.
bool parallelFor(int count,
  const std::function<void(int)>& body,
  const ProgressRange& progress,
  int threads = 0);

} // namespace mesh2fab
