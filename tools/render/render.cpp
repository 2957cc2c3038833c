// The `render` program: renders a scene of exercises/scenes/ to a PNG file.
//
// Built twice from this one file: `render` with your code in student/ and
// `render-reference` with the teacher's code in reference/ (RT_IMPLEMENTATION
// says which). Both take the same options; see usage() below.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "tools/cli/args.h"
#include "tools/cli/open_file.h"
#include "tools/render/render_args.h"
#include "tools/cli/terminal.h"

namespace {

// The student's build (render, not render-reference): see the search below.
constexpr bool student_build = std::string_view(RT_IMPLEMENTATION) == "student";

using Options = rt::cli::RenderArgs;

void usage(std::ostream& out, const char* program) {
    out << "usage: " << program << " SCENE [options]     render a scene to SCENE.png\n"
        << "       " << program << " --list              list the scenes\n"
        << "\n"
        << "This is the " << RT_IMPLEMENTATION << " build: its objects and shaders come from " << RT_IMPLEMENTATION
        << "/.\n"
        << "\n"
        << "options:\n"
        << "  -o, --output FILE.png  where to write the image (default: SCENE.png here)\n"
        << "  --width W              image width in pixels (default 640)\n"
        << "  --height H             image height in pixels (default 480, or W * 3/4)\n"
        << "                         another size keeps the horizontal field of view\n"
        << "  --threads N            how many threads render (default: all cores)\n"
        << "  --spp N                rays per pixel, averaged (anti-aliasing; default 1:\n"
        << "                         through the pixel centre, as the course and the grader do)\n"
        << "  --scale S              multiply every length in the scene by S\n"
        << "  --offset X,Y,Z         then move the whole scene by (X, Y, Z)\n"
        << "  --count N              object count of generated scenes (`random`)\n"
        << "  --seed S               random seed of generated scenes and of --spp (default 1)\n"
        << "  --open                 show the picture with the system's viewer when it is written\n"
        << "  --grid                 search with your grid of sheet 13 (grid.cpp) and say how many\n"
        << "                         objects were asked per pixel (compare: --brute-force)\n"
        << "  --compare              write yours | the teacher's picture | where they differ,\n"
        << "                         side by side, and count the pixels that differ\n"
        << "  -h, --help             show this help\n"
        << "  --version              show the version\n"
        << "\n"
        << "for benchmarks:\n"
        << "  --brute-force          one thread, every object asked for every ray: the plain\n"
        << "                         search the fast one is compared with (same image)\n";
}

void list_scenes(std::ostream& out) {
    const std::vector<rt::SceneInfo> scenes = rt::all_scenes();
    std::size_t column = 0;  // the descriptions start in one column
    for (const rt::SceneInfo& info : scenes) column = std::max(column, info.name.size());
    for (const rt::SceneInfo& info : scenes)
        out << "  " << info.name << std::string(column - info.name.size() + 2, ' ') << info.description << '\n';
}

// A one-line progress bar on stderr, drawn only on a terminal and only once
// the render has taken longer than a second.
class ProgressBar {
public:
    ProgressBar() : enabled_(rt::cli::is_terminal(stderr)), start_(Clock::now()), last_(start_) {}

    void update(int done, int total) {
        if (!enabled_) return;
        const auto now = Clock::now();
        if (now - start_ < std::chrono::seconds(1) || (now - last_ < std::chrono::milliseconds(100) && done < total))
            return;
        last_ = now;
        const int width = 40;
        const int filled = int(std::lround(double(width) * done / total));
        std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                     int(100.0 * done / total));
        std::fflush(stderr);
        drawn_ = true;
    }

    void finish() {
        if (drawn_) std::fprintf(stderr, "\r%60s\r", "");
    }

private:
    using Clock = std::chrono::steady_clock;
    bool enabled_;
    bool drawn_ = false;
    Clock::time_point start_, last_;
};

// The teacher's picture of the scene (exercises/pictures/SCENE.png, 640 x 480).
rt::Image teacher_picture(const std::string& scene) {
#ifdef RT_TEACHER_PICTURES
    const std::string path = std::string(RT_TEACHER_PICTURES) + "/" + scene + ".png";
#else
    const std::string path = "exercises/pictures/" + scene + ".png";
#endif
    try {
        return rt::read_png(path, rt::PngFormat::any);
    } catch (const rt::Error& e) {
        throw std::invalid_argument("there is no teacher's picture of " + scene + " to compare with (" + e.what() +
                                    "); the pictures are those of exercises/pictures/");
    }
}

// Writes yours | the teacher's | the difference (bright where they differ)
// side by side; returns the number of pixels that differ by more than 1 level.
int write_comparison(const std::string& output, const std::string& scene, const rt::Image& mine) {
    const rt::Image teacher = teacher_picture(scene);
    if (teacher.width != mine.width || teacher.height != mine.height)
        throw std::invalid_argument("the teacher's picture of " + scene + " has another size");
    rt::Image strip(3 * mine.width, mine.height);
    int differing = 0;
    for (int i = 0; i < mine.height; ++i)
        for (int j = 0; j < mine.width; ++j) {
            const std::uint8_t* a = mine.pixel(i, j);
            const std::uint8_t* b = teacher.pixel(i, j);
            int largest = 0;
            for (int c = 0; c < 3; ++c) {
                strip.pixel(i, j)[c] = a[c];
                strip.pixel(i, j + mine.width)[c] = b[c];
                largest = std::max(largest, std::abs(int(a[c]) - int(b[c])));
            }
            if (largest > 1) ++differing;
            const std::uint8_t shade = std::uint8_t(std::min(255, 4 * largest));
            std::uint8_t* d = strip.pixel(i, j + 2 * mine.width);
            d[0] = shade, d[1] = shade, d[2] = std::uint8_t(shade / 2);
        }
    rt::write_png(output, strip);
    return differing;
}

int run(const Options& o, const char* program) {
    const rt::SceneInfo* info = rt::find_scene(o.scene);
    if (info == nullptr) {
        std::cerr << "error: unknown scene '" << o.scene << "'. The scenes are:\n";
        list_scenes(std::cerr);
        return 2;
    }
    if (o.compare && (o.width || o.height || o.scale != 1.0 || !(o.offset == rt::Vec3{0.0, 0.0, 0.0}) || o.samples_per_pixel != 1))
        throw std::invalid_argument("--compare renders the scene as the teacher's picture shows it: leave out "
                                    "--width, --height, --scale, --offset and --spp");
    const int width = o.width.value_or(640);
    const int height = o.height.value_or(o.width ? std::max(1, (width * 3) / 4) : 480);
    rt::check_resolution(width, height);  // before anything is allocated
    const std::string output = o.output.empty() ? o.scene + ".png" : o.output;
    rt::check_writable(output);  // fail now, not after a long render

    rt::Scene scene = info->make(o.params);
    if (o.scale != 1.0 || !(o.offset == rt::Vec3{0.0, 0.0, 0.0})) scene = rt::transformed(scene, o.scale, o.offset);
    scene.camera = scene.camera.with_resolution(width, height);

    ProgressBar bar;
    rt::RenderOptions options;
    options.threads = o.brute_force ? 1 : o.threads;
    // The search structures (bounding boxes, direction buffers, one-sided
    // planes) are exact only for functions that keep the contract, and a
    // student's may not yet: `render` shows the student's functions as they
    // are, with the plain search; `render-reference` keeps every shortcut.
    options.accelerate = !o.brute_force && !student_build;
    options.student_grid = o.grid;
    options.samples_per_pixel = o.samples_per_pixel;
    options.seed = o.params.seed;
    options.progress = [&bar](int done, int total) { bar.update(done, total); };
    rt::RenderStats stats;
    const auto start = std::chrono::steady_clock::now();
    const rt::Image image = rt::render(scene, options, &stats);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bar.finish();

    if (o.compare) {
        const int differing = write_comparison(output, o.scene, image);
        std::printf("%s: wrote %s (%d x %d, yours | the teacher's picture | where they differ) in %.3f s\n", program,
                    output.c_str(), width, height, seconds);
        std::printf("%d pixels differ from the teacher's picture by more than 1 level%s\n", differing,
                    differing == 0 ? ": the same picture" : "");
    } else {
        rt::write_png(output, image);
        std::printf("%s: wrote %s (%d x %d) in %.3f s\n", program, output.c_str(), width, height, seconds);
    }
    if (o.grid || o.brute_force)
        std::printf("%s asked %.1f objects per pixel (intersect calls, for all rays: camera, shadow, mirror)\n",
                    o.grid ? "your grid" : "the plain search", double(stats.intersect_calls) / (double(width) * height));
    if (o.open && !rt::cli::open_with_viewer(output))
        std::fprintf(stderr, "note: no picture viewer could be started; open %s yourself\n", output.c_str());
    if (stats.nan_pixels > 0) {
        std::fprintf(stderr,
                     "warning: %lld pixels came out as NaN (not a number) and are drawn magenta: some function\n"
                     "returned NaN, e.g. normalize() of the zero vector or sqrt() of a negative number.\n",
                     stats.nan_pixels);
        return 3;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const char* program = RT_PROGRAM_NAME;
    try {
        const Options o = rt::cli::parse_render_args(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) {
            usage(std::cout, program);
            return 0;
        }
        if (o.version) {
            std::cout << program << ' ' << RT_VERSION << " (the raytracing course in C++, " << RT_IMPLEMENTATION << " build)\n";
            return 0;
        }
        if (o.list) {
            list_scenes(std::cout);
            return 0;
        }
        if (o.scene.empty()) {
            usage(std::cerr, program);
            return 2;
        }
        return run(o, program);
    } catch (const std::invalid_argument& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    } catch (const rt::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
}
