// What the two kinds of child process (children/process.cpp: the unit-check
// children; worker/worker_process_*.cpp: the workers) share of the platform:
// the names of the ways a process dies, and (Windows) building a command line.
#pragma once

#include <string>

namespace rt::grader {

#if defined(_WIN32)
// "STATUS_ACCESS_VIOLATION", ...; "" for a code that is no known exception.
std::string windows_exception_name(unsigned long code);
// UTF-8 to the UTF-16 of Windows' wide functions.
std::wstring widen(const std::string& text);
// Appends the argument quoted for CommandLineToArgvW, which the C runtime uses to split the line.
void append_quoted(std::wstring& line, const std::wstring& argument);
#else
// "SIGSEGV", ...; "signal N" for others.
std::string signal_name(int signal);
#endif

}  // namespace rt::grader
