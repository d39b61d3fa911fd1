// Independent tasks on a few threads: task(k) for every k in [0, count), each once, on up
// to `threads` threads (the calling thread among them). Once a task throws, no new task
// starts, and the first exception is rethrown after every thread has stopped. Each task
// writes only its own result, so the results do not depend on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace gsr {

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& task);

}  // namespace gsr
