// The worker's side of its two channels to the judge: requests come in on
// one, answers go out on the other (POSIX: file descriptors 3 and 4, set up
// by WorkerProcess; Windows: the handles named on the command line).
#pragma once

#include <cstdint>
#include <string>

namespace rt::grader::worker {

class Channel {
public:
    Channel(std::intptr_t input, std::intptr_t output) : input_(input), output_(output) {}
    // The next frame's payload; false at the end of the requests (or a broken one).
    bool read_frame(std::string& payload);
    // Writes the payload as one frame; false if the judge no longer listens.
    bool write_frame(const std::string& payload);

private:
    bool read_exactly(char* data, std::size_t size);
    bool write_all(const char* data, std::size_t size);
    std::intptr_t input_, output_;
};

// The processor time this process has used so far, in seconds.
double process_cpu_seconds();

}  // namespace rt::grader::worker
