// The judge's side of the calls (in the unit-check child, which holds no
// student code either): for each check a fresh worker, started at the
// check's first call and ended with the check. The exercise functions the
// checks call are defined in proxy.cpp: each one sends its inputs here.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "grader/worker/wire.h"
#include "grader/worker/worker_process.h"

namespace rt::grader {

// What went wrong with a worker during a check: the student's code crashed,
// ended the program, ran too long or sent something malformed.
struct WorkerTrouble {
    enum class Kind { crashed, exited, cpu_time, wall_time, file_size, malformed, not_run, no_worker };
    Kind kind = Kind::crashed;
    std::string function;  // the call that was running ("" between calls: at start or end)
    std::string detail;    // the signal, the exit code, or what was malformed
};
std::string_view trouble_kind_name(WorkerTrouble::Kind kind);  // "crashed", "cpu_time", ... (records)
std::optional<WorkerTrouble::Kind> trouble_kind_from_name(std::string_view name);

// How a worker ended, as the trouble it caused (an exit with status 0
// counts too: the grader decides whether that was expected).
WorkerTrouble trouble_from_end(const WorkerEnd& end);

// Thrown by a proxy when the call could not be answered; the check ends there.
struct WorkerLost : std::runtime_error {
    WorkerLost() : std::runtime_error("the worker process ended") {}
};

// Thrown by a proxy when the student's function threw: what it said.
struct StudentThrew : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The calls of one function during a check: how many, how much processor
// time they took in the worker, and how many answered what the unchanged
// stub answers (rt::inf, 0 or the zero vector): "not implemented yet" is
// said only of a function that gave no other answer.
struct CallTiming {
    long long calls = 0;
    long long stub_answers = 0;
    double seconds = 0.0;
};

struct CheckWork {
    std::optional<WorkerTrouble> trouble;
    WorkerOutput output;                       // what the student's code printed
    std::map<std::string, CallTiming> timing;  // by function name
};

class WorkerLink {
public:
    // Set up once per unit-check child: the worker program and its limits.
    static void configure(const std::string& program, const WorkerLimits& limits);
    static WorkerLink& get();

    // Sends the request, returns the answer's value: exactly value_size
    // bytes (anything else is a malformed answer). Throws WorkerLost or
    // StudentThrew.
    std::string call(wire::Function f, const std::string& request, std::size_t value_size);
    // For call's value_size: an answer whose length the caller checks itself.
    static constexpr std::size_t any_size = std::size_t(-1);

    void begin_check();
    // Ends the check's worker; what happened during the check.
    CheckWork end_check();

private:
    [[noreturn]] void lose(WorkerTrouble::Kind kind, wire::Function f, std::string detail);
    std::string program_;
    WorkerLimits limits_;
    std::optional<WorkerProcess> worker_;
    CheckWork work_;
    int timeouts_ = 0;
};

}  // namespace rt::grader
