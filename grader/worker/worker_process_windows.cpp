#include "grader/worker/worker_process.h"

#include "grader/children/process_names.h"

// The Windows side of worker_process.h (worker_process_posix.cpp is the
// other; each file is empty elsewhere): CreateProcess
// with three anonymous pipes whose handles the worker inherits (it is told
// their numbers: --channel IN OUT), in a job object that limits memory,
// processor time and the number of processes, and that ends the worker and
// everything it started at once. The job also keeps any process of the
// worker's from escaping: there is nothing left to kill afterwards.
#if defined(_WIN32)
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#define WIN32_LEAN_AND_MEAN
#define NOMINMAX
#include <windows.h>

namespace fs = std::filesystem;

namespace rt::grader {

namespace {

using Clock = std::chrono::steady_clock;

std::string exception_name(DWORD code) {
    const std::string name = windows_exception_name(code);
    return name.empty() ? "exception code " + std::to_string(code) : name;
}

void close_quietly(HANDLE& h) {
    if (h != nullptr && h != INVALID_HANDLE_VALUE) CloseHandle(h);
    h = nullptr;
}

}  // namespace

struct WorkerProcess::Impl {
    WorkerLimits limits;
    bool interactive = false;
    std::size_t max_answers = 0;
    HANDLE process = nullptr, job = nullptr;
    HANDLE requests = nullptr, answers_pipe = nullptr, output_pipe = nullptr;
    std::string error;
    fs::path folder;
    Clock::time_point deadline;
    std::thread output_thread, answer_thread;
    WorkerOutput output;
    std::string answers;
    bool overflow = false, finished = false, killed_for_time = false, started = false;
    WorkerEnd end;
    double cpu = 0.0;

    // Reads a pipe until every writer has closed it (the job ends them all).
    void drain(HANDLE pipe, bool is_output) {
        char buffer[65536];
        for (;;) {
            DWORD got = 0;
            if (!ReadFile(pipe, buffer, sizeof buffer, &got, nullptr) || got == 0) return;
            if (is_output) {
                const std::size_t room = limits.output_cap - std::min(limits.output_cap, output.text.size());
                output.text.append(buffer, std::min<std::size_t>(room, got));
                output.dropped += got - std::min<std::size_t>(room, got);
            } else {
                const std::size_t room = max_answers - std::min(max_answers, answers.size());
                answers.append(buffer, std::min<std::size_t>(room, got));
                if (got > room) overflow = true;
            }
        }
    }
};

WorkerProcess::WorkerProcess(const std::string& program, const std::vector<std::string>& arguments,
                             const WorkerLimits& limits, bool interactive, std::size_t max_answers)
    : impl_(std::make_unique<Impl>()) {
    Impl& w = *impl_;
    w.limits = limits, w.interactive = interactive, w.max_answers = max_answers;
    static std::atomic<int> counter{0};
    std::error_code error;
    w.folder = fs::temp_directory_path() / ("rt-worker-" + std::to_string(GetCurrentProcessId()) + "-" + std::to_string(++counter));
    fs::create_directories(w.folder, error);
    if (error) {
        w.error = "cannot create a scratch folder";
        return;
    }
    SECURITY_ATTRIBUTES inherit{sizeof(SECURITY_ATTRIBUTES), nullptr, TRUE};
    HANDLE request_read = nullptr, answer_write = nullptr, output_write = nullptr;
    if (!CreatePipe(&request_read, &w.requests, &inherit, 0) || !CreatePipe(&w.answers_pipe, &answer_write, &inherit, 0) ||
        !CreatePipe(&w.output_pipe, &output_write, &inherit, 0)) {
        w.error = "cannot create the worker's channels";
        return;
    }
    // The judge's ends are not inherited.
    SetHandleInformation(w.requests, HANDLE_FLAG_INHERIT, 0);
    SetHandleInformation(w.answers_pipe, HANDLE_FLAG_INHERIT, 0);
    SetHandleInformation(w.output_pipe, HANDLE_FLAG_INHERIT, 0);
    HANDLE null_input = CreateFileW(L"NUL", GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_WRITE, &inherit, OPEN_EXISTING, 0, nullptr);

    w.job = CreateJobObjectW(nullptr, nullptr);
    JOBOBJECT_EXTENDED_LIMIT_INFORMATION info{};
    info.BasicLimitInformation.LimitFlags = JOB_OBJECT_LIMIT_KILL_ON_JOB_CLOSE | JOB_OBJECT_LIMIT_DIE_ON_UNHANDLED_EXCEPTION |
                                            JOB_OBJECT_LIMIT_JOB_TIME | JOB_OBJECT_LIMIT_ACTIVE_PROCESS;
    info.BasicLimitInformation.PerJobUserTimeLimit.QuadPart = LONGLONG(limits.cpu_seconds * 1e7);  // 100 ns units
    info.BasicLimitInformation.ActiveProcessLimit = 1;  // the worker itself: it may start no other program
    if (limits.memory_mb > 0) {
        info.BasicLimitInformation.LimitFlags |= JOB_OBJECT_LIMIT_PROCESS_MEMORY;
        info.ProcessMemoryLimit = SIZE_T(limits.memory_mb) * 1024 * 1024;
    }
    if (w.job != nullptr) SetInformationJobObject(w.job, JobObjectExtendedLimitInformation, &info, sizeof info);

    std::wstring line;
    append_quoted(line, widen(program));
    line += L" --channel " + std::to_wstring(reinterpret_cast<std::uintptr_t>(request_read)) + L" " +
            std::to_wstring(reinterpret_cast<std::uintptr_t>(answer_write));
    for (const std::string& argument : arguments) {
        line += L' ';
        append_quoted(line, widen(argument));
    }
    STARTUPINFOW startup{};
    startup.cb = sizeof startup;
    startup.dwFlags = STARTF_USESTDHANDLES;
    startup.hStdInput = null_input;
    startup.hStdOutput = output_write;
    startup.hStdError = output_write;
    PROCESS_INFORMATION process{};
    w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wall_seconds));
    const UINT previous_mode = SetErrorMode(SEM_FAILCRITICALERRORS | SEM_NOGPFAULTERRORBOX);
    const std::wstring folder = w.folder.wstring();
    const BOOL ok = CreateProcessW(nullptr, line.data(), nullptr, nullptr, TRUE, CREATE_SUSPENDED | CREATE_NO_WINDOW,
                                   nullptr, folder.c_str(), &startup, &process);
    SetErrorMode(previous_mode);
    CloseHandle(request_read);
    CloseHandle(answer_write);
    CloseHandle(output_write);
    if (null_input != INVALID_HANDLE_VALUE) CloseHandle(null_input);
    if (!ok) {
        w.error = "cannot start " + program + " (error " + std::to_string(GetLastError()) + ")";
        return;
    }
    if (w.job != nullptr) AssignProcessToJobObject(w.job, process.hProcess);
    ResumeThread(process.hThread);
    CloseHandle(process.hThread);
    w.process = process.hProcess;
    w.started = true;
    w.output_thread = std::thread([&w] { w.drain(w.output_pipe, true); });
    if (!interactive) w.answer_thread = std::thread([&w] { w.drain(w.answers_pipe, false); });
}

WorkerProcess::~WorkerProcess() {
    if (started()) finish();
    Impl& w = *impl_;
    for (HANDLE* h : {&w.requests, &w.answers_pipe, &w.output_pipe, &w.process, &w.job}) close_quietly(*h);
    std::error_code ignored;
    if (!w.folder.empty()) fs::remove_all(w.folder, ignored);
}

bool WorkerProcess::started() const { return impl_->started && !impl_->finished; }
const std::string& WorkerProcess::error() const { return impl_->error; }

bool WorkerProcess::send(const std::string& framed) {
    Impl& w = *impl_;
    DWORD put = 0;
    return WriteFile(w.requests, framed.data(), DWORD(framed.size()), &put, nullptr) && put == framed.size();
}

WorkerProcess::Received WorkerProcess::receive(std::string& payload, std::size_t max_size) {
    Impl& w = *impl_;
    // Anonymous pipes have no time-outs: wait until the bytes are there.
    auto read_exactly = [&](char* data, std::size_t size) {
        std::size_t done = 0;
        while (done < size) {
            DWORD available = 0;
            if (!PeekNamedPipe(w.answers_pipe, nullptr, 0, nullptr, &available, nullptr)) return Received::closed;
            if (available == 0) {
                if (Clock::now() > w.deadline) return Received::timed_out;
                if (WaitForSingleObject(w.process, 1) == WAIT_OBJECT_0) {
                    if (!PeekNamedPipe(w.answers_pipe, nullptr, 0, nullptr, &available, nullptr) || available == 0)
                        return Received::closed;
                }
                continue;
            }
            DWORD got = 0;
            const DWORD want = DWORD(std::min<std::size_t>(size - done, available));
            if (!ReadFile(w.answers_pipe, data + done, want, &got, nullptr) || got == 0) return Received::closed;
            done += got;
        }
        return Received::frame;
    };
    std::uint32_t size = 0;
    Received r = read_exactly(reinterpret_cast<char*>(&size), sizeof size);
    if (r != Received::frame) return r;
    if (size > max_size) return Received::malformed;
    payload.assign(size, '\0');
    return read_exactly(payload.data(), size);
}

WorkerEnd WorkerProcess::finish() {
    Impl& w = *impl_;
    if (w.finished || !w.started) return w.end;
    w.finished = true;
    close_quietly(w.requests);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(w.deadline - Clock::now()).count();
    if (WaitForSingleObject(w.process, DWORD(std::max<long long>(0, left))) == WAIT_TIMEOUT) w.killed_for_time = true;
    if (w.job != nullptr) TerminateJobObject(w.job, 1);  // the worker, and whatever it started
    else TerminateProcess(w.process, 1);
    WaitForSingleObject(w.process, INFINITE);
    FILETIME created, ended, kernel, user;
    if (GetProcessTimes(w.process, &created, &ended, &kernel, &user)) {
        auto ticks = [](const FILETIME& t) { return (std::uint64_t(t.dwHighDateTime) << 32) | t.dwLowDateTime; };
        w.cpu = 1e-7 * double(ticks(kernel) + ticks(user));
    }
    if (w.output_thread.joinable()) w.output_thread.join();
    if (w.answer_thread.joinable()) w.answer_thread.join();
    DWORD code = 0;
    GetExitCodeProcess(w.process, &code);
    WorkerEnd& end = w.end;
    if (w.killed_for_time) end.kind = WorkerEnd::Kind::wall_time;
    else if (w.cpu >= w.limits.cpu_seconds - 0.05 && code == 1) end.kind = WorkerEnd::Kind::cpu_time;
    else if (code >= 0xC0000000) end.kind = WorkerEnd::Kind::crashed, end.signal = exception_name(code);
    else end.kind = WorkerEnd::Kind::exited, end.exit_code = int(code);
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

void kill_stray_workers() {}  // the job object left none
std::string worker_user() { return {}; }
void hide_from_workers(const std::string&) {}

}  // namespace rt::grader

#endif  // _WIN32
