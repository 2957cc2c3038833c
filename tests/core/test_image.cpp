#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"

namespace fs = std::filesystem;

namespace {

// A folder of its own for each test case, emptied first.
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::current_path() / "image-test-output" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

rt::Image gradient(int width, int height) {
    rt::Image image(width, height);
    for (int i = 0; i < height; ++i)
        for (int j = 0; j < width; ++j) {
            std::uint8_t* p = image.pixel(i, j);
            p[0] = std::uint8_t(j * 255 / std::max(1, width - 1));
            p[1] = std::uint8_t(i * 255 / std::max(1, height - 1));
            p[2] = std::uint8_t((i * 7 + j * 13) % 256);
        }
    return image;
}

std::vector<char> bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
    std::ofstream(file, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

TEST_SUITE("image") {
    TEST_CASE("PNG round trip: the pixels written are the pixels read") {
        const fs::path dir = scratch("round-trip");
        for (auto [w, h] : {std::pair{1, 1}, std::pair{640, 480}, std::pair{3, 17}, std::pair{1600, 1200}}) {
            const rt::Image image = gradient(w, h);
            const std::string file = (dir / (std::to_string(w) + "-wide.png")).string();
            rt::write_png(file, image);
            const rt::Image back = rt::read_png(file, rt::PngFormat::rgb8_only);
            CHECK(back.width == w);
            CHECK(back.height == h);
            CHECK(back.rgb == image.rgb);
        }
    }

    TEST_CASE("the seed renders are 8-bit RGB and readable") {
        const rt::Image seed = rt::read_png(RT_TEST_DATA_DIR "/seed-renders/example1.png", rt::PngFormat::rgb8_only);
        CHECK(seed.width == 640);
        CHECK(seed.height == 480);
    }

    TEST_CASE("writing replaces a file in one step and leaves no temporary file") {
        const fs::path dir = scratch("atomic");
        const std::string file = (dir / "out.png").string();
        rt::write_png(file, gradient(8, 8));
        rt::write_png(file, gradient(16, 4));
        CHECK(rt::read_png(file).width == 16);
        int entries = 0;
        for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
        CHECK(entries == 1);
    }

    TEST_CASE("a failed write keeps the old file intact") {
        const fs::path dir = scratch("keep");
        const std::string file = (dir / "keep.png").string();
        rt::write_png(file, gradient(8, 8));
        const std::vector<char> before = bytes_of(file);
        rt::Image broken;  // empty: cannot be written
        CHECK_THROWS_AS(rt::write_png(file, broken), rt::ImageError);
        CHECK(bytes_of(file) == before);
        CHECK_THROWS_WITH_AS(rt::write_png((dir / "missing" / "x.png").string(), gradient(2, 2)),
                             doctest::Contains("does not exist or is not writable"), rt::ImageError);
        CHECK_THROWS_WITH_AS(rt::check_writable(dir.string()), doctest::Contains("it is a folder"), rt::ImageError);
    }

    TEST_CASE("broken files give a clear ImageError, never a crash") {
        const fs::path dir = scratch("broken");
        const std::string good = (dir / "good.png").string();
        rt::write_png(good, gradient(64, 64));
        const std::vector<char> bytes = bytes_of(good);

        CHECK_THROWS_WITH_AS(rt::read_png((dir / "nothing-here.png").string()), doctest::Contains("no such file"),
                             rt::ImageError);

        write_bytes(dir / "text.png", {'h', 'e', 'l', 'l', 'o'});
        CHECK_THROWS_WITH_AS(rt::read_png((dir / "text.png").string()), doctest::Contains("not a PNG"), rt::ImageError);

        // Cut off in the middle of the pixel data.
        write_bytes(dir / "truncated.png", std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2));
        CHECK_THROWS_WITH_AS(rt::read_png((dir / "truncated.png").string()), doctest::Contains("truncated"),
                             rt::ImageError);

        // Cut off inside the header.
        write_bytes(dir / "header.png", std::vector<char>(bytes.begin(), bytes.begin() + 20));
        CHECK_THROWS_AS(rt::read_png((dir / "header.png").string()), rt::ImageError);

        // Flipped bits in the pixel data (the chunk checksum no longer fits).
        std::vector<char> flipped = bytes;
        for (std::size_t k = 60; k < flipped.size() - 20; k += 7) flipped[k] = char(flipped[k] ^ 0x5a);
        write_bytes(dir / "flipped.png", flipped);
        CHECK_THROWS_AS(rt::read_png((dir / "flipped.png").string()), rt::ImageError);
    }

    TEST_CASE("impossible sizes are refused before any memory is allocated") {
        CHECK_THROWS_WITH_AS(rt::Image(0, 10), doctest::Contains("at least 1 x 1"), rt::ImageError);
        CHECK_THROWS_AS(rt::Image(-640, 480), rt::ImageError);
        CHECK_THROWS_WITH_AS(rt::check_resolution(1000000, 1000000), doctest::Contains("too large"), rt::ImageError);
        CHECK_THROWS_AS(rt::check_resolution(rt::max_image_side + 1, 1), rt::ImageError);
        CHECK_NOTHROW(rt::check_resolution(1920, 1440));
    }
}
