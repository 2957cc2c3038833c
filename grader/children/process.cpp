#include "grader/children/process.h"

#include "grader/children/process_names.h"

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <thread>

#if defined(_WIN32)
#define WIN32_LEAN_AND_MEAN
#define NOMINMAX
#include <windows.h>
#else
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif
#if defined(__APPLE__)
#include <mach-o/dyld.h>
#endif
#endif

namespace rt::grader {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

#if defined(_WIN32)

namespace {

std::string crash_name(DWORD code) { return windows_exception_name(code); }

}  // namespace

ChildOutcome run_child(const std::string& program, const std::vector<std::string>& arguments, const ChildLimits& limits,
                       const std::string& log_path, std::string* channel) {
    ChildOutcome outcome;
    if (channel != nullptr) {
        outcome.error = "a result channel is not supported on Windows";
        return outcome;
    }
    SECURITY_ATTRIBUTES inherit{sizeof(SECURITY_ATTRIBUTES), nullptr, TRUE};
    HANDLE log = CreateFileW(widen(log_path).c_str(), GENERIC_WRITE, FILE_SHARE_READ, &inherit, CREATE_ALWAYS,
                             FILE_ATTRIBUTE_NORMAL, nullptr);
    if (log == INVALID_HANDLE_VALUE) {
        outcome.error = "cannot create " + log_path;
        return outcome;
    }
    // A job object limits the memory and lets us end the child with all it started.
    HANDLE job = CreateJobObjectW(nullptr, nullptr);
    JOBOBJECT_EXTENDED_LIMIT_INFORMATION info{};
    info.BasicLimitInformation.LimitFlags = JOB_OBJECT_LIMIT_KILL_ON_JOB_CLOSE | JOB_OBJECT_LIMIT_DIE_ON_UNHANDLED_EXCEPTION;
    if (limits.memory_mb > 0) {
        info.BasicLimitInformation.LimitFlags |= JOB_OBJECT_LIMIT_PROCESS_MEMORY;
        info.ProcessMemoryLimit = SIZE_T(limits.memory_mb) * 1024 * 1024;
    }
    if (job != nullptr) SetInformationJobObject(job, JobObjectExtendedLimitInformation, &info, sizeof info);

    std::wstring line;
    append_quoted(line, widen(program));
    for (const std::string& argument : arguments) {
        line += L' ';
        append_quoted(line, widen(argument));
    }
    STARTUPINFOW startup{};
    startup.cb = sizeof startup;
    startup.dwFlags = STARTF_USESTDHANDLES;
    startup.hStdInput = nullptr;
    startup.hStdOutput = log;
    startup.hStdError = log;
    PROCESS_INFORMATION process{};
    const auto start = Clock::now();
    // No error dialog boxes in the child: a crash must end it, not wait for a click.
    const UINT previous_mode = SetErrorMode(SEM_FAILCRITICALERRORS | SEM_NOGPFAULTERRORBOX);
    const BOOL started = CreateProcessW(nullptr, line.data(), nullptr, nullptr, TRUE, CREATE_SUSPENDED | CREATE_NO_WINDOW,
                                        nullptr, nullptr, &startup, &process);
    SetErrorMode(previous_mode);
    CloseHandle(log);
    if (!started) {
        outcome.error = "cannot start " + program + " (error " + std::to_string(GetLastError()) + ")";
        if (job != nullptr) CloseHandle(job);
        return outcome;
    }
    if (job != nullptr) AssignProcessToJobObject(job, process.hProcess);
    ResumeThread(process.hThread);
    CloseHandle(process.hThread);

    const DWORD wait = WaitForSingleObject(process.hProcess, DWORD(limits.timeout_seconds * 1000.0));
    if (wait == WAIT_TIMEOUT) {
        TerminateProcess(process.hProcess, 1);
        WaitForSingleObject(process.hProcess, INFINITE);
        outcome.kind = ChildOutcome::Kind::timed_out;
    } else {
        DWORD code = 0;
        GetExitCodeProcess(process.hProcess, &code);
        const std::string name = crash_name(code);
        if (!name.empty() || code >= 0xC0000000) {
            outcome.kind = ChildOutcome::Kind::crashed;
            outcome.crash_name = name.empty() ? "exception code " + std::to_string(code) : name;
        } else {
            outcome.kind = ChildOutcome::Kind::exited;
            outcome.exit_code = int(code);
        }
    }
    outcome.seconds = seconds_since(start);
    CloseHandle(process.hProcess);
    if (job != nullptr) CloseHandle(job);
    return outcome;
}

std::string own_executable(const char* argv0) {
    std::wstring path(32768, L'\0');
    const DWORD size = GetModuleFileNameW(nullptr, path.data(), DWORD(path.size()));
    if (size == 0 || size >= path.size()) return argv0;
    path.resize(size);
    return std::filesystem::path(path).string();
}

long long process_id() { return (long long)GetCurrentProcessId(); }

void keep_out_of_reach() {}

#else  // POSIX: Linux, macOS

namespace {

// Waits a little, longer the longer the child has run: most children end
// within milliseconds, and the grader should not sleep past that.
void wait_a_little(double elapsed) {
    const double step = elapsed < 0.01 ? 0.0002 : elapsed < 0.2 ? 0.001 : 0.005;
    std::this_thread::sleep_for(std::chrono::duration<double>(step));
}


// In the child, between fork and exec: only async-signal-safe calls.
[[noreturn]] void become_child(const char* program, char* const* argv, const char* log_path, long long memory_mb,
                               int channel) {
    if (channel >= 0 && channel != 3) {
        dup2(channel, 3);
        close(channel);
    }
    const int null_input = open("/dev/null", O_RDONLY);
    if (null_input >= 0) dup2(null_input, 0);
    const int log = open(log_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) {
        dup2(log, 1);
        dup2(log, 2);
    }
    rlimit no_core{0, 0};  // a crash must not leave a core file in the student's folder
    setrlimit(RLIMIT_CORE, &no_core);
    if (memory_mb > 0) {
        const rlim_t bytes = rlim_t(memory_mb) * 1024 * 1024;
        rlimit memory{bytes, bytes};
        setrlimit(RLIMIT_AS, &memory);  // not enforced on macOS; harmless there
    }
    execv(program, argv);
    _exit(127);
}

}  // namespace

ChildOutcome run_child(const std::string& program, const std::vector<std::string>& arguments, const ChildLimits& limits,
                       const std::string& log_path, std::string* channel) {
    ChildOutcome outcome;
    int pipe_ends[2] = {-1, -1};
    if (channel != nullptr) {
        if (pipe(pipe_ends) != 0) {
            outcome.error = "cannot create the child's result channel";
            return outcome;
        }
        // Moved above 3, so that dup2 onto 3 in the child overwrites neither end.
        for (int& fd : pipe_ends) {
            const int moved = fcntl(fd, F_DUPFD_CLOEXEC, 10);
            close(fd);
            fd = moved;
        }
    }
    std::vector<std::string> owned{program};
    owned.insert(owned.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : owned) argv.push_back(argument.data());
    argv.push_back(nullptr);

    const auto start = Clock::now();
    const pid_t pid = fork();
    if (pid < 0) {
        outcome.error = "cannot start a child process (fork failed)";
        return outcome;
    }
    if (pid == 0) become_child(program.c_str(), argv.data(), log_path.c_str(), limits.memory_mb, pipe_ends[1]);
    std::thread reader;
    if (channel != nullptr) {
        close(pipe_ends[1]);
        reader = std::thread([fd = pipe_ends[0], channel] {
            char buffer[65536];
            for (;;) {
                const ssize_t got = read(fd, buffer, sizeof buffer);
                if (got < 0 && errno == EINTR) continue;
                if (got <= 0) break;
                channel->append(buffer, std::size_t(got));
            }
            close(fd);
        });
    }
    // The reader ends when the child (and anything that inherited the pipe) is gone.
    struct JoinAtEnd {
        std::thread& t;
        ~JoinAtEnd() {
            if (t.joinable()) t.join();
        }
    } join_at_end{reader};

    int status = 0;
    for (;;) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        const double elapsed = seconds_since(start);
        if (elapsed > limits.timeout_seconds) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            outcome.kind = ChildOutcome::Kind::timed_out;
            outcome.seconds = seconds_since(start);
            return outcome;
        }
        wait_a_little(elapsed);
    }
    outcome.seconds = seconds_since(start);
    if (WIFSIGNALED(status)) {
        outcome.kind = ChildOutcome::Kind::crashed;
        outcome.crash_name = signal_name(WTERMSIG(status));
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
        outcome.error = "cannot run " + program;
    } else {
        outcome.kind = ChildOutcome::Kind::exited;
        outcome.exit_code = WEXITSTATUS(status);
    }
    return outcome;
}

std::string own_executable(const char* argv0) {
#if defined(__APPLE__)
    char buffer[4096];
    std::uint32_t size = sizeof buffer;
    if (_NSGetExecutablePath(buffer, &size) == 0) return std::filesystem::weakly_canonical(buffer).string();
#else
    std::error_code error;
    const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) return path.string();
#endif
    return std::filesystem::absolute(argv0).string();
}

long long process_id() { return (long long)getpid(); }

void keep_out_of_reach() {
#if defined(__linux__)
    prctl(PR_SET_DUMPABLE, 0, 0, 0, 0);
#endif
}

#endif

}  // namespace rt::grader
