#include "grader/worker/channel.h"

#include <cerrno>

#include "grader/worker/wire.h"

#if defined(_WIN32)
#define WIN32_LEAN_AND_MEAN
#define NOMINMAX
#include <windows.h>
#else
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>
#endif

namespace rt::grader::worker {

bool Channel::read_exactly(char* data, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
#if defined(_WIN32)
        DWORD got = 0;
        if (!ReadFile(reinterpret_cast<HANDLE>(input_), data + done, DWORD(size - done), &got, nullptr) || got == 0)
            return false;
#else
        const ssize_t got = ::read(int(input_), data + done, size - done);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) return false;
#endif
        done += std::size_t(got);
    }
    return true;
}

bool Channel::write_all(const char* data, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
#if defined(_WIN32)
        DWORD put = 0;
        if (!WriteFile(reinterpret_cast<HANDLE>(output_), data + done, DWORD(size - done), &put, nullptr) || put == 0)
            return false;
#else
        const ssize_t put = ::write(int(output_), data + done, size - done);
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) return false;
#endif
        done += std::size_t(put);
    }
    return true;
}

bool Channel::read_frame(std::string& payload) {
    std::uint32_t size = 0;
    if (!read_exactly(reinterpret_cast<char*>(&size), sizeof size) || size > wire::max_frame) return false;
    payload.assign(size, '\0');
    return read_exactly(payload.data(), size);
}

bool Channel::write_frame(const std::string& payload) {
    const std::string framed = wire::frame(payload);
    return write_all(framed.data(), framed.size());
}

double process_cpu_seconds() {
#if defined(_WIN32)
    FILETIME created, ended, kernel, user;
    if (!GetProcessTimes(GetCurrentProcess(), &created, &ended, &kernel, &user)) return 0.0;
    auto ticks = [](const FILETIME& t) { return (std::uint64_t(t.dwHighDateTime) << 32) | t.dwLowDateTime; };
    return 1e-7 * double(ticks(kernel) + ticks(user));
#else
    timespec t{};
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) return 0.0;
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
#endif
}

}  // namespace rt::grader::worker
