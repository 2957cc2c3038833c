#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace rt {

int thread_count(int count, int threads) {
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    return std::clamp(threads, 1, std::max(1, count));
}

void parallel_for(int count, int threads, const std::function<void(int index, int thread)>& work) {
    if (count <= 0) return;
    threads = thread_count(count, threads);
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto run = [&](int thread) {
        try {
            for (int k = next++; k < count; k = next++) work(k, thread);
        } catch (...) {
            next = count;  // the other threads take no new work
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
        }
    };
    std::vector<std::thread> helpers;
    helpers.reserve(std::size_t(threads));
    try {
        for (int t = 1; t < threads; ++t) helpers.emplace_back(run, t);
    } catch (const std::system_error&) {
        // refused: the threads started so far (and this one) do the work
    }
    run(0);
    for (std::thread& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace rt
