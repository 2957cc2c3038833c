// Running student code in a child process: the only platform-specific code
// of the grader (process.cpp: fork/exec/waitpid/setrlimit on Linux and
// macOS, CreateProcess and a job object on Windows).
#pragma once

#include <string>
#include <vector>

namespace rt::grader {

struct ChildLimits {
    double timeout_seconds = 5.0;  // wall-clock time; then the child is killed
    long long memory_mb = 2048;    // address space (POSIX) / committed memory (Windows); 0 = no limit
};

struct ChildOutcome {
    enum class Kind {
        exited,           // ended by itself: exit_code
        crashed,          // killed by a signal / a Windows exception: crash_name
        timed_out,        // ran longer than the time limit
        failed_to_start,  // error says why
    };
    Kind kind = Kind::failed_to_start;
    int exit_code = 0;
    std::string crash_name;  // "SIGSEGV", "SIGABRT", ... or "STATUS_ACCESS_VIOLATION", ...
    std::string error;
    double seconds = 0.0;
};

// Runs `program` with `arguments`; its standard output and error go to the
// file `log_path`, its standard input is empty.
// channel (POSIX): if given, the child also gets a pipe as file descriptor 3
// ("--result-fd 3"), and everything it writes there ends up in *channel: no
// file that another process of the same user could rewrite. (Windows: not
// supported; pass a file instead.)
ChildOutcome run_child(const std::string& program, const std::vector<std::string>& arguments, const ChildLimits& limits,
                       const std::string& log_path, std::string* channel = nullptr);

// Linux: no other process of this user (a worker, say) may read this
// process's memory, environment or open files through /proc (PR_SET_DUMPABLE).
void keep_out_of_reach();

// The path of the running program (to start it again as a child).
std::string own_executable(const char* argv0);

// A number that differs between processes running at the same time.
long long process_id();

}  // namespace rt::grader
