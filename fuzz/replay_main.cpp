// Runs a fuzz target on files, without libFuzzer: the regression test of
// the inputs the fuzzer found (fuzz/corpus/), with any compiler.
//   fuzz-replay-NAME FILE_OR_FOLDER...
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    long long inputs = 0;
    for (int k = 1; k < argc; ++k) {
        std::vector<fs::path> files;
        if (fs::is_directory(argv[k])) {
            for (const auto& entry : fs::directory_iterator(argv[k]))
                if (entry.is_regular_file()) files.push_back(entry.path());
        } else {
            files.emplace_back(argv[k]);
        }
        for (const fs::path& file : files) {
            std::ifstream in(file, std::ios::binary);
            if (!in) {
                std::fprintf(stderr, "cannot read %s\n", file.string().c_str());
                return 1;
            }
            const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            ++inputs;
        }
    }
    std::printf("%lld inputs replayed, no crash\n", inputs);
    return inputs > 0 ? 0 : 1;
}
