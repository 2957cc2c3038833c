// Work shared among threads: the one loop that every parallel part of the
// project uses (the renderer's tiles, the PNG compressor's pieces, the
// bounding-volume tree's halves, the grader's renders and checks).
#pragma once

#include <functional>

namespace rt {

// Runs work(index, thread) for every index in [0, count), on at most
// `threads` threads (0: one per processor core; never more than count), the
// calling thread among them as thread 0. Indices are handed out in
// increasing order to whichever thread is free, so any work that does not
// depend on the order gives the same result with any number of threads.
//
// If the system refuses to start a thread (a process limit, little memory),
// the threads that did start do all the work. The first exception thrown by
// a work item stops the handing out of indices; it is thrown again here
// once every thread has finished.
void parallel_for(int count, int threads, const std::function<void(int index, int thread)>& work);

// The number of threads parallel_for uses for `threads` (0: the cores) and `count` items.
int thread_count(int count, int threads);

}  // namespace rt
