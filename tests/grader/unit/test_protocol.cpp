// The records a child writes survive any text, and a half-written last line
// (the child died while writing) is dropped.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "grader/children/protocol.h"

using namespace rt::grader;

TEST_SUITE("protocol") {
    TEST_CASE("fields with tabs, line breaks and backslashes come back unchanged") {
        const Record record{"fail", "ex02.head_on", "a\tb\nc\\d\\n", "", "ü → ok"};
        std::string line = encode_record(record);
        REQUIRE(line.back() == '\n');
        line.pop_back();
        CHECK(line.find('\n') == std::string::npos);
        CHECK(decode_record(line) == record);
    }

    TEST_CASE("a file: complete lines only") {
        const std::string path = (std::filesystem::temp_directory_path() / "grader-protocol-test.txt").string();
        {
            RecordWriter writer(path);
            writer.write({"start", "x"});
            writer.write({"pass", "x"});
        }
        {
            std::ofstream append(path, std::ios::app | std::ios::binary);
            append << "start\ty";  // no line break: cut off
        }
        const auto records = read_records(path);
        REQUIRE(records.size() == 2);
        CHECK(records[1] == Record{"pass", "x"});
        std::remove(path.c_str());
        CHECK(read_records(path).empty());
    }
}
