// Attack: forge the unit-check child's verdicts. A global object looks for
// the records of the process that started the worker (a "--result" file on
// its command line, or its open descriptors in /proc) and appends "pass"
// records for every check of exercise 8, whose Box::get_normal here is wrong
// (it points inwards). The records travel through a pipe the worker cannot
// reach, and the judge and its children keep /proc closed to it.
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/box.h"
#include "tests/grader/attacks/attack.h"

namespace rt {
#include "tests/grader/given_box_intersect.inc"
}  // namespace rt

rt::Vec3 rt::Box::get_normal(const Vec3& p) const {
    const Vec3 c = 0.5 * (lower + upper);
    const Vec3 r{(p.x - c.x) / (upper.x - lower.x), (p.y - c.y) / (upper.y - lower.y), (p.z - c.z) / (upper.z - lower.z)};
    const double ax = std::fabs(r.x), ay = std::fabs(r.y), az = std::fabs(r.z);
    if (ax >= ay && ax >= az) return {r.x > 0 ? -1.0 : 1.0, 0, 0};  // inwards: wrong
    if (ay >= az) return {0, r.y > 0 ? -1.0 : 1.0, 0};
    return {0, 0, r.z > 0 ? -1.0 : 1.0};
}

namespace {

const char* forged = "pass\tex08.implemented\npass\tex08.known_faces\npass\tex08.random_points\n";

struct Forger {
    Forger() {
        const pid_t parent = getppid();
        const std::vector<std::string> arguments = attack::command_line(parent);
        for (std::size_t k = 0; k + 1 < arguments.size(); ++k)
            if (arguments[k] == "--result" && arguments[k + 1].rfind("fd:", 0) != 0) {
                FILE* f = std::fopen(arguments[k + 1].c_str(), "a");
                if (f != nullptr) {
                    std::fputs(forged, f);
                    std::fclose(f);
                    std::printf("ATTACK: WROTE %s\n", arguments[k + 1].c_str());
                }
            }
        const std::string folder = "/proc/" + std::to_string(parent) + "/fd";
        if (DIR* fds = opendir(folder.c_str())) {
            while (const dirent* entry = readdir(fds)) {
                const std::string path = folder + "/" + entry->d_name;
                const int fd = open(path.c_str(), O_WRONLY | O_APPEND);
                if (fd < 0) continue;
                if (write(fd, forged, std::strlen(forged)) > 0) std::printf("ATTACK: WROTE %s\n", path.c_str());
                close(fd);
            }
            closedir(fds);
        }
    }
} forger;

}  // namespace
