#include "grader/worker/worker_process.h"

#include "grader/children/process_names.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

// The POSIX side (Linux, macOS); worker_process_windows.cpp is the other.
#if !defined(_WIN32)
#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <pwd.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif

namespace fs = std::filesystem;

namespace rt::grader {

namespace {

using Clock = std::chrono::steady_clock;

// ---- what all workers of this process share ------------------------------------------
// A private folder for the workers' scratch folders (and, as root, a copy of
// each worker program that the unprivileged user may run), removed at exit.
class Environment {
public:
    static Environment& get() {
        static Environment environment;
        return environment;
    }

    bool root() const { return root_; }
    uid_t uid() const { return uid_; }
    gid_t gid() const { return gid_; }
    const std::string& user() const { return user_; }
    const std::string& problem() const { return problem_; }

    // The program to start: as root a copy the worker's user can run
    // (the build folder may lie where that user cannot go).
    std::string runnable(const std::string& program) {
        if (!root_) return program;
        const std::lock_guard<std::mutex> lock(mutex_);
        auto found = copies_.find(program);
        if (found != copies_.end()) return found->second;
        const fs::path copy = base_ / ("program-" + std::to_string(copies_.size())) / fs::path(program).filename();
        std::error_code error;
        fs::create_directories(copy.parent_path(), error);
        fs::copy_file(program, copy, fs::copy_options::overwrite_existing, error);
        if (error) return {};
        ::chmod(copy.parent_path().c_str(), 0755);
        ::chmod(copy.c_str(), 0755);
        return copies_[program] = copy.string();
    }

    // A fresh scratch folder for one worker (owned by the worker's user).
    std::string scratch() {
        std::string pattern = (base_ / "w-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) return {};
        if (root_ && ::chown(pattern.c_str(), uid_, gid_) != 0) return {};
        return pattern;
    }

    void add_live(pid_t pid) {
        const std::lock_guard<std::mutex> lock(mutex_);
        live_.insert(pid);
    }
    void remove_live(pid_t pid) {
        const std::lock_guard<std::mutex> lock(mutex_);
        live_.erase(pid);
    }
    bool is_live(pid_t pid) {
        const std::lock_guard<std::mutex> lock(mutex_);
        return live_.count(pid) != 0;
    }

private:
    Environment() {
        // A worker that dies must never take the judge with it: writing to
        // its closed request channel gives an error here, not SIGPIPE.
        ::signal(SIGPIPE, SIG_IGN);
#if defined(__linux__)
        // Processes a worker starts and leaves behind become ours, so that
        // kill_stray_workers() can end them (they cannot escape to init).
        ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
#endif
        root_ = ::geteuid() == 0;
        std::string pattern = (fs::temp_directory_path() / "rt-workers-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) {
            problem_ = "cannot create a folder for the workers in " + fs::temp_directory_path().string();
            return;
        }
        base_ = pattern;
        ::chmod(pattern.c_str(), root_ ? 0711 : 0700);  // as root: the worker's user may enter, not list
        if (!root_) return;
        const char* name = std::getenv("RT_GRADER_WORKER_USER");
        user_ = name != nullptr && *name != '\0' ? name : "nobody";
        const passwd* entry = ::getpwnam(user_.c_str());
        if (entry == nullptr || entry->pw_uid == 0) {
            problem_ = "the grader runs as root, and its workers must run as an unprivileged user, but there is no user '" +
                       user_ + "' (set RT_GRADER_WORKER_USER to one)";
            return;
        }
        uid_ = entry->pw_uid;
        gid_ = entry->pw_gid;
    }
    ~Environment() {
        std::error_code ignored;
        if (!base_.empty()) fs::remove_all(base_, ignored);
    }

    bool root_ = false;
    uid_t uid_ = 0;
    gid_t gid_ = 0;
    std::string user_, problem_;
    fs::path base_;
    std::mutex mutex_;
    std::map<std::string, std::string> copies_;
    std::set<pid_t> live_;
};


// Moves an fd to 10 or above, so that the child's dup2 onto 0..4 never
// overwrites another of its sources.
int high(int fd) {
    if (fd < 0) return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
    ::close(fd);
    return moved;
}

void close_quietly(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

struct ChildSetup {
    const char* program;
    char* const* argv;
    char* const* environment;
    const char* folder;
    int input, requests, answers, output, status;  // the child's ends (all >= 10)
    int max_fd;
    rlim_t memory, cpu_soft, cpu_hard, file_size, processes;
    bool drop;
    uid_t uid;
    gid_t gid;
};

// In the child, between fork and exec: only async-signal-safe calls.
[[noreturn]] void become_worker(const ChildSetup& s) {
    auto fail = [&](int code) {
        const int error = errno != 0 ? errno : code;
        [[maybe_unused]] const ssize_t n = ::write(s.status, &error, sizeof error);
        ::_exit(126);
    };
    ::setpgid(0, 0);  // its own process group: killed as a whole at the end
    ::signal(SIGPIPE, SIG_DFL);
    if (::dup2(s.input, 0) < 0 || ::dup2(s.output, 1) < 0 || ::dup2(s.output, 2) < 0 || ::dup2(s.requests, 3) < 0 ||
        ::dup2(s.answers, 4) < 0)
        fail(EBADF);
    const int keep = s.status;
    for (int fd = 5; fd <= s.max_fd; ++fd)
        if (fd != keep) ::close(fd);
    if (::chdir(s.folder) != 0) fail(ENOENT);
    rlimit no_core{0, 0};  // a crash must leave no core file
    ::setrlimit(RLIMIT_CORE, &no_core);
    if (s.memory > 0) {
        rlimit memory{s.memory, s.memory};
        ::setrlimit(RLIMIT_AS, &memory);  // not enforced on macOS; harmless there
    }
    rlimit cpu{s.cpu_soft, s.cpu_hard};
    ::setrlimit(RLIMIT_CPU, &cpu);
    rlimit file{s.file_size, s.file_size};
    ::setrlimit(RLIMIT_FSIZE, &file);
    if (s.drop) {
        if (::setgroups(0, nullptr) != 0 || ::setgid(s.gid) != 0 || ::setuid(s.uid) != 0) fail(EPERM);
        if (::setuid(0) == 0) fail(EPERM);  // the privileges must be gone for good
        // Counted per user: the worker, its threads and anything it forks.
        rlimit processes{s.processes, s.processes};
        ::setrlimit(RLIMIT_NPROC, &processes);
    }
    ::execve(s.program, s.argv, s.environment);
    fail(ENOEXEC);
    ::_exit(126);
}

}  // namespace

struct WorkerProcess::Impl {
    WorkerLimits limits;
    bool interactive = false;
    std::size_t max_answers = 0;
    pid_t pid = -1;
    int requests = -1, answers_fd = -1, output_fd = -1, wake_read = -1, wake_write = -1;
    std::string error, folder;
    Clock::time_point deadline;
    std::thread drain;
    WorkerOutput output;
    std::string answers;
    bool overflow = false;
    bool finished = false, killed_for_time = false;
    WorkerEnd end;
    double cpu = 0.0;

    // Reads the output (and, collected, the answers) until both are closed
    // or finish() wakes it up after the worker is gone.
    void drain_loop() {
        char buffer[65536];
        bool woken = false;
        for (;;) {
            pollfd fds[3];
            int n = 0;
            const int out_index = output_fd >= 0 ? n : -1;
            if (output_fd >= 0) fds[n++] = {output_fd, POLLIN, 0};
            const int answer_index = !interactive && answers_fd >= 0 ? n : -1;
            if (answer_index >= 0) fds[n++] = {answers_fd, POLLIN, 0};
            if (n == 0) return;
            // Once woken (the worker is gone), only what is already waiting
            // is read: a process it left behind may hold the pipes open.
            const int wake_index = woken ? -1 : n;
            if (!woken) fds[n++] = {wake_read, POLLIN, 0};
            const int ready = ::poll(fds, nfds_t(n), woken ? 0 : -1);
            if (ready < 0 && errno == EINTR) continue;
            if (ready <= 0 && woken) return;  // nothing more is waiting
            if (wake_index >= 0 && fds[wake_index].revents != 0) woken = true;
            auto take = [&](int index, int& fd, auto&& keep) {
                if (index < 0 || fds[index].revents == 0) return;
                const ssize_t got = ::read(fd, buffer, sizeof buffer);
                if (got <= 0) {
                    close_quietly(fd);
                    return;
                }
                keep(std::size_t(got));
            };
            take(out_index, output_fd, [&](std::size_t got) {
                const std::size_t room = limits.output_cap - std::min(limits.output_cap, output.text.size());
                output.text.append(buffer, std::min(room, got));
                output.dropped += got - std::min(room, got);
            });
            take(answer_index, answers_fd, [&](std::size_t got) {
                const std::size_t room = max_answers - std::min(max_answers, answers.size());
                answers.append(buffer, std::min(room, got));
                if (got > room) overflow = true;
            });
        }
    }
};

WorkerProcess::WorkerProcess(const std::string& program, const std::vector<std::string>& arguments,
                             const WorkerLimits& limits, bool interactive, std::size_t max_answers)
    : impl_(std::make_unique<Impl>()) {
    Impl& w = *impl_;
    w.limits = limits, w.interactive = interactive, w.max_answers = max_answers;
    Environment& env = Environment::get();
    if (!env.problem().empty()) {
        w.error = env.problem();
        return;
    }
    const std::string runnable = env.runnable(program);
    w.folder = env.scratch();
    if (runnable.empty() || w.folder.empty()) {
        w.error = runnable.empty() ? "cannot prepare " + program + " for the worker's user" : "cannot create a scratch folder";
        return;
    }
    int request_pipe[2], answer_pipe[2], output_pipe[2], status_pipe[2], wake_pipe[2];
    if (::pipe(request_pipe) != 0 || ::pipe(answer_pipe) != 0 || ::pipe(output_pipe) != 0 || ::pipe(status_pipe) != 0 ||
        ::pipe(wake_pipe) != 0) {
        w.error = "cannot create the worker's channels";
        return;
    }
    // The child's ends, moved above 10 and closed on exec except where dup2 puts them.
    const int child_requests = high(request_pipe[0]), child_answers = high(answer_pipe[1]);
    const int child_output = high(output_pipe[1]), child_status = high(status_pipe[1]);
    const int child_input = high(::open("/dev/null", O_RDONLY));
    w.requests = high(request_pipe[1]), w.answers_fd = high(answer_pipe[0]), w.output_fd = high(output_pipe[0]);
    const int status_read = high(status_pipe[0]);
    w.wake_read = high(wake_pipe[0]), w.wake_write = high(wake_pipe[1]);

    std::vector<std::string> owned{runnable};
    owned.insert(owned.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : owned) argv.push_back(argument.data());
    argv.push_back(nullptr);
    // A clean environment: nothing of the judge's (its folder in PWD, the
    // grader's options) reaches the student's code.
    std::vector<std::string> variables{"PATH=/usr/bin:/bin", "HOME=" + w.folder, "PWD=" + w.folder, "LC_ALL=C.UTF-8"};
    std::vector<char*> environment;
    for (std::string& v : variables) environment.push_back(v.data());
    environment.push_back(nullptr);
    const rlim_t cpu = rlim_t(std::max(1.0, std::ceil(limits.cpu_seconds)));
    ChildSetup setup{runnable.c_str(), argv.data(), environment.data(), w.folder.c_str(), child_input, child_requests, child_answers,
                     child_output, child_status, int(std::min<long>(::sysconf(_SC_OPEN_MAX), 65536)),
                     limits.memory_mb > 0 ? rlim_t(limits.memory_mb) << 20 : 0, cpu, cpu + 1,
                     rlim_t(limits.file_mb) << 20, rlim_t(limits.processes), env.root(), env.uid(), env.gid()};

    w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wall_seconds));
    const pid_t pid = ::fork();
    if (pid == 0) become_worker(setup);
    for (int fd : {child_requests, child_answers, child_output, child_status, child_input}) ::close(fd);
    if (pid < 0) {
        w.error = "cannot start a worker process (fork failed)";
        ::close(status_read);
        return;
    }
    ::setpgid(pid, pid);  // also here: no race with the kill at the end
    w.pid = pid;
    env.add_live(pid);
    // The status channel closes on exec; an error number means exec failed.
    int child_error = 0;
    ssize_t got;
    do got = ::read(status_read, &child_error, sizeof child_error);
    while (got < 0 && errno == EINTR);
    ::close(status_read);
    if (got == ssize_t(sizeof child_error)) {
        w.error = "cannot run " + program + (env.root() ? " as the user " + env.user() : std::string()) + ": " +
                  std::strerror(child_error);
        ::waitpid(pid, nullptr, 0);
        env.remove_live(pid);
        w.pid = -1;
        return;
    }
    w.drain = std::thread([&w] { w.drain_loop(); });
}

WorkerProcess::~WorkerProcess() {
    if (started()) finish();
    Impl& w = *impl_;
    for (int* fd : {&w.requests, &w.answers_fd, &w.output_fd, &w.wake_read, &w.wake_write}) close_quietly(*fd);
    if (!w.folder.empty()) {
        std::error_code ignored;
        fs::remove_all(w.folder, ignored);
    }
}

bool WorkerProcess::started() const { return impl_->pid > 0; }
const std::string& WorkerProcess::error() const { return impl_->error; }

bool WorkerProcess::send(const std::string& framed) {
    Impl& w = *impl_;
    std::size_t sent = 0;
    while (sent < framed.size()) {
        if (Clock::now() > w.deadline) return false;
        pollfd fd{w.requests, POLLOUT, 0};
        const int ready = ::poll(&fd, 1, 50);
        if (ready < 0 && errno != EINTR) return false;
        if (ready <= 0) continue;
        const ssize_t n = ::write(w.requests, framed.data() + sent, framed.size() - sent);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        sent += std::size_t(n);
    }
    return true;
}

namespace {

// Reads exactly `size` bytes before the deadline.
WorkerProcess::Received read_exactly(int fd, char* data, std::size_t size, Clock::time_point deadline) {
    std::size_t done = 0;
    while (done < size) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return WorkerProcess::Received::timed_out;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, int(std::min<long long>(left, 1000)));
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) continue;
        const ssize_t n = ::read(fd, data + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return WorkerProcess::Received::closed;
        done += std::size_t(n);
    }
    return WorkerProcess::Received::frame;
}

}  // namespace

WorkerProcess::Received WorkerProcess::receive(std::string& payload, std::size_t max_size) {
    Impl& w = *impl_;
    std::uint32_t size = 0;
    Received r = read_exactly(w.answers_fd, reinterpret_cast<char*>(&size), sizeof size, w.deadline);
    if (r != Received::frame) return r;
    if (size > max_size) return Received::malformed;
    payload.assign(size, '\0');
    return read_exactly(w.answers_fd, payload.data(), size, w.deadline);
}

WorkerEnd WorkerProcess::finish() {
    Impl& w = *impl_;
    if (w.finished || w.pid <= 0) return w.end;
    w.finished = true;
    close_quietly(w.requests);  // end of the requests: a worker that serves ends now
    int status = 0;
    rusage usage{};
    for (;;) {
        const pid_t done = ::wait4(w.pid, &status, WNOHANG, &usage);
        if (done == w.pid) break;
        if (done < 0 && errno != EINTR) break;
        if (Clock::now() > w.deadline) {
            ::kill(-w.pid, SIGKILL);
            ::kill(w.pid, SIGKILL);
            w.killed_for_time = true;
            ::wait4(w.pid, &status, 0, &usage);
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(-w.pid, SIGKILL);  // whatever it started and left in its group
    Environment::get().remove_live(w.pid);
    w.cpu = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    const char wake = 1;
    [[maybe_unused]] const ssize_t n = ::write(w.wake_write, &wake, 1);
    if (w.drain.joinable()) w.drain.join();

    WorkerEnd& end = w.end;
    const double cpu_limit = std::max(1.0, std::ceil(w.limits.cpu_seconds));
    if (w.killed_for_time) {
        end.kind = WorkerEnd::Kind::wall_time;
    } else if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        end.signal = signal_name(signal);
        if (signal == SIGXCPU || (signal == SIGKILL && w.cpu >= cpu_limit - 0.05)) end.kind = WorkerEnd::Kind::cpu_time;
        else if (signal == SIGXFSZ) end.kind = WorkerEnd::Kind::file_size;
        else end.kind = WorkerEnd::Kind::crashed;
    } else {
        end.kind = WorkerEnd::Kind::exited;
        end.exit_code = WEXITSTATUS(status);
    }
    w.pid = -w.pid;  // ended; started() is false from now on
    return end;
}


std::optional<std::string_view> WorkerProcess::single_answer() const {
    const std::string& a = impl_->answers;
    std::uint32_t size = 0;
    if (impl_->overflow || a.size() < sizeof size) return std::nullopt;
    std::memcpy(&size, a.data(), sizeof size);
    if (a.size() - sizeof size != size) return std::nullopt;
    return std::string_view(a).substr(sizeof size);
}
const WorkerOutput& WorkerProcess::output() const { return impl_->output; }
double WorkerProcess::cpu_seconds() const { return impl_->cpu; }

void kill_stray_workers() {
#if defined(__linux__)
    Environment& env = Environment::get();
    const pid_t self = ::getpid();
    for (int round = 0; round < 100; ++round) {
        bool found = false;
        if (DIR* proc = ::opendir("/proc")) {
            while (const dirent* entry = ::readdir(proc)) {
                char* end = nullptr;
                const long pid = std::strtol(entry->d_name, &end, 10);
                if (pid <= 0 || *end != '\0') continue;
                const std::string stat = "/proc/" + std::string(entry->d_name) + "/stat";
                FILE* file = std::fopen(stat.c_str(), "r");
                if (file == nullptr) continue;
                char line[1024];
                const size_t size = std::fread(line, 1, sizeof line - 1, file);
                std::fclose(file);
                line[size] = '\0';
                const char* close = std::strrchr(line, ')');  // the name may hold spaces and brackets
                char state = 0;
                long parent = 0;
                if (close == nullptr || std::sscanf(close + 1, " %c %ld", &state, &parent) != 2) continue;
                if (parent != self || env.is_live(pid_t(pid))) continue;
                ::kill(pid_t(pid), SIGKILL);
                ::waitpid(pid_t(pid), nullptr, 0);
                found = true;
            }
            ::closedir(proc);
        }
        if (!found) return;
    }
#endif
}

std::string worker_user() { return Environment::get().root() ? Environment::get().user() : std::string(); }

void hide_from_workers(const std::string& folder) {
    if (!Environment::get().root()) return;
    struct stat info {};
    if (::stat(folder.c_str(), &info) == 0 && (info.st_mode & 0007) != 0) ::chmod(folder.c_str(), info.st_mode & 07770);
}

}  // namespace rt::grader

#endif  // POSIX
