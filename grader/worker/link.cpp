#include "grader/worker/link.h"

namespace rt::grader {

namespace {

struct Names {
    WorkerTrouble::Kind kind;
    std::string_view name;
};
constexpr Names kind_names[] = {
    {WorkerTrouble::Kind::crashed, "crashed"},     {WorkerTrouble::Kind::exited, "exited"},
    {WorkerTrouble::Kind::cpu_time, "cpu_time"},   {WorkerTrouble::Kind::wall_time, "wall_time"},
    {WorkerTrouble::Kind::file_size, "file_size"}, {WorkerTrouble::Kind::malformed, "malformed"},
    {WorkerTrouble::Kind::not_run, "not_run"},     {WorkerTrouble::Kind::no_worker, "no_worker"},
};

WorkerLink* the_link = nullptr;

// How a worker ended, as the trouble it caused.
void describe_end(const WorkerEnd& end, WorkerTrouble& t) {
    switch (end.kind) {
        case WorkerEnd::Kind::exited: t.kind = WorkerTrouble::Kind::exited, t.detail = std::to_string(end.exit_code); break;
        case WorkerEnd::Kind::crashed: t.kind = WorkerTrouble::Kind::crashed, t.detail = end.signal; break;
        case WorkerEnd::Kind::cpu_time: t.kind = WorkerTrouble::Kind::cpu_time; break;
        case WorkerEnd::Kind::wall_time: t.kind = WorkerTrouble::Kind::wall_time; break;
        case WorkerEnd::Kind::file_size: t.kind = WorkerTrouble::Kind::file_size; break;
        case WorkerEnd::Kind::failed_to_start: t.kind = WorkerTrouble::Kind::no_worker, t.detail = end.error; break;
    }
}

// What the unchanged stub of f answers: rt::inf for an intersect, 0 for
// diffuse_shader and reflectance, the cell (0, 0, 0) for cell_of, no object
// in any cell for fill_grid, "nothing" for grid_nearest, the zero vector for the rest.
bool is_stub_answer(wire::Function f, const std::string& value) {
    wire::Reader in(value);
    if (f == wire::Function::cell_of) return value.find_first_not_of('\0') == std::string::npos;
    if (f == wire::Function::grid_nearest) return in.i32() < 0;
    if (f == wire::Function::intersect_all) return false;  // given code
    if (f == wire::Function::grid_nearest_rays) {  // a count, then (place, t, calls) per ray
        const std::uint32_t rays = in.u32();
        for (std::uint32_t k = 0; k < rays && in.remaining() >= 20; ++k) {
            if (in.i32() >= 0) return false;
            in.f64(), in.u64();
        }
        return true;
    }
    if (f == wire::Function::fill_grid) {  // a count of cells, then each cell's count and places
        const std::uint32_t cells = in.u32();
        for (std::uint32_t k = 0; k < cells && !in.at_end(); ++k)
            if (in.u32() != 0) return false;
        return true;
    }
    if (value.size() == sizeof(double)) {
        const double x = in.f64();
        return wire::answers_t(f) ? x == inf : x == 0.0;
    }
    const Vec3 a = in.vec();
    return a.x == 0.0 && a.y == 0.0 && a.z == 0.0;
}

}  // namespace

WorkerTrouble trouble_from_end(const WorkerEnd& end) {
    WorkerTrouble t;
    describe_end(end, t);
    return t;
}

std::string_view trouble_kind_name(WorkerTrouble::Kind kind) {
    for (const Names& n : kind_names)
        if (n.kind == kind) return n.name;
    return "?";
}

std::optional<WorkerTrouble::Kind> trouble_kind_from_name(std::string_view name) {
    for (const Names& n : kind_names)
        if (n.name == name) return n.kind;
    return std::nullopt;
}

void WorkerLink::configure(const std::string& program, const WorkerLimits& limits) {
    static WorkerLink link;
    link.program_ = program;
    link.limits_ = limits;
    the_link = &link;
}

WorkerLink& WorkerLink::get() {
    if (the_link == nullptr) throw std::logic_error("an exercise function was called outside a check");
    return *the_link;
}

void WorkerLink::lose(WorkerTrouble::Kind kind, wire::Function f, std::string detail) {
    WorkerTrouble trouble{kind, std::string(wire::function_name(f)), std::move(detail)};
    if (worker_) {
        const WorkerEnd end = worker_->finish();
        // How it ended says more than how the channel broke (a crash shows
        // as a closed channel), except for a malformed answer.
        if (!(kind == WorkerTrouble::Kind::malformed && end.kind == WorkerEnd::Kind::exited)) describe_end(end, trouble);
        work_.output = worker_->output();
        worker_.reset();
    }
    if (trouble.kind == WorkerTrouble::Kind::cpu_time || trouble.kind == WorkerTrouble::Kind::wall_time) ++timeouts_;
    work_.trouble = std::move(trouble);
    throw WorkerLost();
}

std::string WorkerLink::call(wire::Function f, const std::string& request, std::size_t value_size) {
    if (work_.trouble) throw WorkerLost();  // the check already lost its worker
    if (!worker_) {
        // After two time-outs the remaining checks are not run: nobody
        // should wait for every endless loop.
        if (timeouts_ >= 2) lose(WorkerTrouble::Kind::not_run, f, "");
        worker_.emplace(program_, std::vector<std::string>{"serve"}, limits_, true);
        if (!worker_->started()) {
            const std::string why = worker_->error();
            worker_.reset();
            lose(WorkerTrouble::Kind::no_worker, f, why);
        }
    }
    wire::Writer message;
    message.u8(std::uint8_t(f));
    if (!worker_->send(wire::frame(message.bytes() + request))) lose(WorkerTrouble::Kind::crashed, f, "");
    std::string answer;
    switch (worker_->receive(answer, wire::max_frame)) {
        case WorkerProcess::Received::frame: break;
        case WorkerProcess::Received::closed: lose(WorkerTrouble::Kind::crashed, f, "");
        case WorkerProcess::Received::timed_out: lose(WorkerTrouble::Kind::wall_time, f, "");
        case WorkerProcess::Received::malformed: lose(WorkerTrouble::Kind::malformed, f, "an answer too long");
    }
    try {
        wire::Reader in(answer);
        const std::uint8_t status = in.u8();
        const double seconds = in.f64();
        CallTiming& timing = work_.timing[std::string(wire::function_name(f))];
        ++timing.calls;
        if (seconds >= 0.0 && seconds < 1e6) timing.seconds += seconds;
        if (status == std::uint8_t(wire::Status::exception)) {
            std::string what = in.text();
            if (what.size() > wire::max_message) what.resize(wire::max_message);
            throw StudentThrew(what);
        }
        if (status != std::uint8_t(wire::Status::value)) throw wire::WireError("an unknown answer");
        if (value_size != any_size && in.remaining() != value_size) throw wire::WireError("an answer of the wrong size");
        std::string value = answer.substr(answer.size() - std::size_t(in.remaining()));
        if (is_stub_answer(f, value)) ++timing.stub_answers;
        return value;
    } catch (const wire::WireError& e) {
        lose(WorkerTrouble::Kind::malformed, f, e.what());
    }
    throw WorkerLost();  // not reached
}

void WorkerLink::begin_check() { work_ = {}; }

CheckWork WorkerLink::end_check() {
    if (worker_) {
        const WorkerEnd end = worker_->finish();
        work_.output = worker_->output();
        worker_.reset();
        // Every answer was given; a worker that then does not end cleanly
        // (a static destructor that crashes, exit(1), ...) is a fault too.
        if (!work_.trouble && !(end.kind == WorkerEnd::Kind::exited && end.exit_code == 0)) {
            WorkerTrouble t;
            describe_end(end, t);
            work_.trouble = t;
        }
    }
    kill_stray_workers();
    CheckWork done = std::move(work_);
    work_ = {};
    return done;
}

}  // namespace rt::grader
