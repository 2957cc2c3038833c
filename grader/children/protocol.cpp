#include "grader/children/protocol.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rt::grader {

std::string encode_record(const Record& fields) {
    std::string line;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        if (k > 0) line += '\t';
        for (char c : fields[k]) {
            if (c == '\\') line += "\\\\";
            else if (c == '\t') line += "\\t";
            else if (c == '\n') line += "\\n";
            else if (c == '\r') line += "\\r";
            else line += c;
        }
    }
    return line + '\n';
}

Record decode_record(std::string_view line) {
    Record fields(1);
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char c = line[k];
        if (c == '\t') {
            fields.emplace_back();
        } else if (c == '\\' && k + 1 < line.size()) {
            const char e = line[++k];
            fields.back() += e == 't' ? '\t' : e == 'n' ? '\n' : e == 'r' ? '\r' : e;
        } else {
            fields.back() += c;
        }
    }
    return fields;
}

std::string read_whole_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
}

std::vector<Record> read_records(const std::string& path) { return parse_records(read_whole_file(path)); }

std::vector<Record> parse_records(const std::string& text) {
    std::vector<Record> records;
    std::size_t start = 0;
    for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', start)) {
        records.push_back(decode_record(std::string_view(text).substr(start, end - start)));
        start = end + 1;
    }
    return records;
}

RecordWriter::RecordWriter(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
    if (file_ == nullptr) throw std::runtime_error("cannot write '" + path + "'");
}

#if defined(_WIN32)
RecordWriter::RecordWriter(int fd) : file_(_fdopen(fd, "wb")) {
#else
RecordWriter::RecordWriter(int fd) : file_(fdopen(fd, "wb")) {
#endif
    if (file_ == nullptr) throw std::runtime_error("cannot write the result channel");
}

RecordWriter::~RecordWriter() { std::fclose(file_); }

void RecordWriter::write(const Record& fields) {
    const std::string line = encode_record(fields);
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
}

}  // namespace rt::grader
