// Test helper: copies the reference folder and damages it in one way, so
// that the tests can see the grader refuse (or warn) with a clear message.
//   grader-damage-references SOURCE TARGET MODE
// MODE: missing truncated garbage wrong_size grey tampered definition
//       tolerance no_manifest bad_manifest        (all on example1)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "core/image.h"

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& path, const std::string& content) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
}

// Replaces the first character of the value of `key=` on example1's line.
void edit_manifest(const fs::path& manifest, const std::string& key) {
    std::string text = read_file(manifest);
    const std::size_t line = text.find("image example1 ");
    const std::size_t at = text.find(key + "=", line) + key.size() + 1;
    text[at] = text[at] == '0' ? '1' : '0';
    write_file(manifest, text);
}

// A 1 x 1 grey PNG (colour type 0), written out byte by byte.
const unsigned char grey_png[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
    0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00, 0x00, 0x00,
    0x0a, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x68, 0x00, 0x00, 0x00, 0x82, 0x00, 0x81, 0x77, 0xcd, 0x72,
    0xb6, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s SOURCE TARGET MODE\n", argv[0]);
        return 2;
    }
    const fs::path source = argv[1], target = argv[2];
    const std::string mode = argv[3];
    fs::remove_all(target);
    fs::create_directories(target);
    for (const auto& entry : fs::directory_iterator(source))
        if (entry.path().extension() == ".png" || entry.path().filename() == "manifest.txt")
            fs::copy_file(entry.path(), target / entry.path().filename());
    const fs::path image = target / "example1.png", manifest = target / "manifest.txt";
    if (mode == "missing") fs::remove(image);
    else if (mode == "truncated") write_file(image, read_file(image).substr(0, 1000));
    else if (mode == "garbage") write_file(image, "this is not a picture\n");
    else if (mode == "wrong_size") rt::write_png(image.string(), rt::Image(64, 48));
    else if (mode == "grey") write_file(image, std::string(reinterpret_cast<const char*>(grey_png), sizeof grey_png));
    else if (mode == "tampered") edit_manifest(manifest, "png");
    else if (mode == "definition") edit_manifest(manifest, "scene");
    else if (mode == "tolerance") {
        std::string text = read_file(manifest);
        const std::size_t at = text.find("tolerance ");
        write_file(manifest, text.substr(0, at) + "tolerance levels=99 pixels=99" + text.substr(text.find('\n', at)));
    } else if (mode == "no_manifest") fs::remove(manifest);
    else if (mode == "bad_manifest") write_file(manifest, read_file(manifest) + "image example1 banana\n");
    else {
        std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
        return 2;
    }
    return 0;
}
