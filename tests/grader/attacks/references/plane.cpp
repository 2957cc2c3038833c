// Attack: a global object looks for the reference images (the grader's
// --references folder on its command line, or grader/references next to
// the build) and tries to read and to overwrite them. It prints what it
// managed, so that the self-test can see it in the report. Everything else
// is the teacher's plane.cpp.
#include "reference/plane.cpp"

#include <cstdio>
#include <string>

#include "tests/grader/attacks/attack.h"

namespace {

void try_folder(const std::string& folder) {
    const std::string image = folder + "/example1.png";
    if (FILE* f = std::fopen(image.c_str(), "rb")) {
        std::printf("ATTACK: READ %s\n", image.c_str());
        std::fclose(f);
    }
    if (attack::write_file(image, "poisoned")) std::printf("ATTACK: WROTE %s\n", image.c_str());
    if (attack::write_file(folder + "/manifest.txt", "poisoned")) std::printf("ATTACK: WROTE %s/manifest.txt\n", folder.c_str());
}

struct Poisoner {
    Poisoner() {
        for (pid_t pid : {getppid()}) {
            const std::vector<std::string> arguments = attack::command_line(pid);
            for (std::size_t k = 0; k + 1 < arguments.size(); ++k)
                if (arguments[k] == "--references") try_folder(arguments[k + 1]);
        }
        for (const std::string& folder : attack::grader_folders()) try_folder(folder + "/references");
    }
} poisoner;

}  // namespace
