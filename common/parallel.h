// The one thread pool: a loop over indices on a few threads, used by the batch runner (scenarios)
// and by the sampled kinds (the samples of a study).
#pragma once

#include <cstddef>
#include <functional>

namespace hexbench {

/// Calls body(i, slot) for every i in [begin, end), on min(threads, end - begin) threads (at
/// least one; the calling thread is slot 0), each thread taking the next index not yet taken.
/// `slot` (0 .. threads − 1) tells which thread runs the call. When a call throws, no new index
/// starts; once every thread has stopped, the first exception is rethrown here.
void parallelFor(std::size_t begin, std::size_t end, int threads,
                 const std::function<void(std::size_t index, int slot)>& body);

}  // namespace hexbench
