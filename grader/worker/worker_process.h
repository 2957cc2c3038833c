// A worker process: a program linked with the student's code, started with
// limits, in a scratch folder, with nothing of the judge's in reach.
//
// What it may use:
//   - processor time (cpu_seconds), real time (wall_seconds), memory,
//     the size of any file it writes, and (when the grader runs as root)
//     the number of processes. At the end, or when a limit is reached, the
//     worker and every process it started are killed.
//   - standard input: empty. Standard output and error: collected by the
//     judge, the first output_cap bytes kept (the student's debug prints).
//   - two channels to the judge: requests in, answers out (frames, wire.h).
//   - a working folder of its own, removed at the end. When the grader runs
//     as root (as on Gradescope) the worker runs as an unprivileged user
//     (`nobody`, or RT_GRADER_WORKER_USER), so it can read or write neither
//     the reference images nor the report files nor the judge's own files.
//
// The platform code lives here and in process.cpp: fork/exec/pipes/setrlimit
// on Linux and macOS, CreateProcess, pipes and a job object on Windows.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

namespace rt::grader {

struct WorkerLimits {
    double cpu_seconds = 5.0;     // processor time of the worker and its threads
    double wall_seconds = 20.0;   // real time: for a worker that sleeps or waits
    long long memory_mb = 2048;   // address space; 0 = no limit
    long long file_mb = 16;       // the largest file it may write
    int processes = 64;           // processes and threads of the worker's user (root only)
    std::size_t output_cap = 16 * 1024;  // bytes of its output the judge keeps
};

// How a worker ended.
struct WorkerEnd {
    enum class Kind {
        exited,           // ended by itself: exit_code
        crashed,          // killed by a signal / a Windows exception: signal
        cpu_time,         // used up its processor time
        wall_time,        // ran past its real-time limit (sleeping, waiting)
        file_size,        // tried to write a file larger than the limit
        failed_to_start,  // error says why (a fault of the grader, not the student)
    };
    Kind kind = Kind::failed_to_start;
    int exit_code = 0;
    std::string signal;  // "SIGSEGV", ... or "STATUS_ACCESS_VIOLATION", ...
    std::string error;
};

// What the worker printed: the first output_cap bytes and how many more there were.
struct WorkerOutput {
    std::string text;
    std::size_t dropped = 0;
};

class WorkerProcess {
public:
    // interactive: the caller sends requests and reads each answer
    // (send/receive); otherwise the answers are collected in the background
    // and read after finish() (single_answer()), at most max_answers bytes.
    WorkerProcess(const std::string& program, const std::vector<std::string>& arguments, const WorkerLimits& limits,
                  bool interactive, std::size_t max_answers = 16u << 20);
    ~WorkerProcess();  // kills the worker if it still runs
    WorkerProcess(const WorkerProcess&) = delete;
    WorkerProcess& operator=(const WorkerProcess&) = delete;

    bool started() const;
    const std::string& error() const;  // why it did not start

    // Interactive mode. send: false if the worker no longer reads.
    bool send(const std::string& framed);
    enum class Received { frame, closed, timed_out, malformed };
    // One frame (without its length) within the real-time limit; `malformed`
    // for a length over `max_size`.
    Received receive(std::string& payload, std::size_t max_size);

    // Closes the request channel, waits for the worker to end (within the
    // real-time limit), then kills what is left of it. Idempotent.
    WorkerEnd finish();
    // Collected mode: the payload of the one frame (wire.h) a one-shot worker
    // answers with; nothing unless its answer channel carried exactly one
    // whole frame of at most max_answers bytes.
    std::optional<std::string_view> single_answer() const;
    const WorkerOutput& output() const;
    double cpu_seconds() const;  // processor time the worker used (after finish)

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// Kills every process this one adopted from ended workers (a worker's
// child that left its process group); Linux only, elsewhere nothing.
// Call when no worker is running, e.g. before writing the report files.
void kill_stray_workers();

// The user the workers run as when the grader runs as root ("" otherwise).
std::string worker_user();

// As root: takes away every other user's access to the folder (the
// reference images), so that no worker can read or replace what it holds.
// Elsewhere nothing: a worker runs as the user, who may read it anyway.
void hide_from_workers(const std::string& folder);

}  // namespace rt::grader
