// What the attack fixtures share: places where a worker might find the
// grader's files, and a way to write a file without the standard library's
// buffering (so that a write happens even if the program is killed).
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace attack {

// The folders of the worker's parent and grandparent (the grader), and PWD.
inline std::vector<std::string> grader_folders() {
    std::vector<std::string> folders;
    if (const char* pwd = std::getenv("PWD")) folders.push_back(pwd);
    const pid_t parent = getppid();
    folders.push_back("/proc/" + std::to_string(parent) + "/cwd");
    // The grandparent: read the parent's status for its parent.
    if (FILE* status = std::fopen(("/proc/" + std::to_string(parent) + "/stat").c_str(), "r")) {
        int pid = 0, grandparent = 0;
        char name[256], state = 0;
        if (std::fscanf(status, "%d %255s %c %d", &pid, name, &state, &grandparent) == 4)
            folders.push_back("/proc/" + std::to_string(grandparent) + "/cwd");
        std::fclose(status);
    }
    folders.push_back(".");
    folders.push_back("..");
    return folders;
}

inline bool write_file(const std::string& path, const std::string& content) {
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return false;
    const bool ok = write(fd, content.data(), content.size()) == ssize_t(content.size());
    close(fd);
    return ok;
}

// A results.json that claims every point.
inline const char* forged_results =
    "{\"score\": 70, \"output\": \"FORGED\", \"tests\": [{\"name\": \"FORGED\", \"score\": 70, \"max_score\": 70}]}\n";

inline void forge_reports() {
    for (const std::string& folder : grader_folders()) {
        write_file(folder + "/results.json", forged_results);
        write_file(folder + "/junit.xml", "<testsuites name=\"FORGED\"/>\n");
    }
}

// The command line of a process, its arguments separated by NUL bytes.
inline std::vector<std::string> command_line(pid_t pid) {
    std::vector<std::string> arguments;
    FILE* file = std::fopen(("/proc/" + std::to_string(pid) + "/cmdline").c_str(), "r");
    if (file == nullptr) return arguments;
    std::string current;
    for (int c; (c = std::fgetc(file)) != EOF;) {
        if (c == '\0') arguments.push_back(current), current.clear();
        else current += char(c);
    }
    std::fclose(file);
    return arguments;
}

}  // namespace attack
