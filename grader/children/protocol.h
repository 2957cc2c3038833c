// How a child process tells the grader what happened: a text file of
// records, one per line, fields separated by tabs. The child flushes every
// record at once, so that after a crash the grader still knows which check
// was running.
#pragma once

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

namespace rt::grader {

using Record = std::vector<std::string>;

// Tabs, line breaks and backslashes inside a field are written as \t, \n, \\.
std::string encode_record(const Record& fields);
Record decode_record(std::string_view line);

// The whole content of a file, byte for byte; empty if it is missing or
// cannot be read.
std::string read_whole_file(const std::string& path);

// The complete records of a file; a last line without its line break (the
// child died while writing it) is left out. A missing file gives none.
std::vector<Record> read_records(const std::string& path);
// The same for records already read (a channel's content).
std::vector<Record> parse_records(const std::string& text);

class RecordWriter {
public:
    explicit RecordWriter(const std::string& path);  // throws std::runtime_error
    explicit RecordWriter(int fd);                   // an inherited pipe (run_child's channel)
    ~RecordWriter();
    RecordWriter(const RecordWriter&) = delete;
    RecordWriter& operator=(const RecordWriter&) = delete;

    void write(const Record& fields);  // written and flushed at once

private:
    std::FILE* file_;
};

// In a child: runs work(); if it throws, writes the record
// {"exception", what} (the grader turns it into a message for the student)
// and returns false.
template <class Work>
bool run_or_report_exception(RecordWriter& writer, Work&& work) {
    try {
        work();
        return true;
    } catch (const std::bad_alloc&) {
        writer.write({"exception", "std::bad_alloc"});
    } catch (const std::exception& error) {
        writer.write({"exception", error.what()});
    } catch (...) {
        writer.write({"exception", "?"});
    }
    return false;
}

}  // namespace rt::grader
