// Run time against error: renders every scene in many configurations and
// compares each image with a ground truth of 1024 samples per pixel.
//
//   rt-bench-tradeoff [-o FILE.csv] [--width W] [--truth-spp N] [--runs R] [--threads T] [--smoke]
//
// Configurations: the fast path with 1, 4, 16, 64 samples per pixel; the
// recursion depth 1..5; the brute-force path (one thread, plain scan); the
// bench tracer (precision_tracer.h) in float and double with naive and
// robust kernels. Scenes: the six of the course and three stress scenes
// (1000 random objects; main moved 10^5 away; main shrunk to 10^-4).
// An ideal renderer draws a moved or scaled scene exactly like the
// original, so their ground truth is the original's.
//
// Errors are in 8-bit levels over all channels: RMSE, the largest
// difference, and the share of pixels where a channel is off by more than one.
// Times: the median of R runs (after one warm-up run), in seconds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "bench/precision_tracer.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "tools/cli/args.h"

namespace {

struct Settings {
    int width = 320;
    int truth_spp = 1024;
    int runs = 3;
    int threads = 2;
    std::string output = "tradeoff.csv";
    bool smoke = false;
};

struct StressScene {
    std::string name;
    std::string base;     // the scene it is made from (and whose truth it shares)
    long long count = 1000;
    double scale = 1.0;
    rt::Vec3 offset{0, 0, 0};
};

struct Errors {
    double rmse = 0.0;
    int largest = 0;
    double percent_off = 0.0;  // pixels with a channel off by more than one level
};

Errors compare(const rt::Image& image, const rt::Image& truth) {
    Errors e;
    double sum = 0.0;
    long long off = 0;
    for (std::size_t k = 0; k < image.rgb.size(); k += 3) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(image.rgb[k + c]) - int(truth.rgb[k + c]));
            sum += double(d) * d;
            worst = std::max(worst, d);
        }
        e.largest = std::max(e.largest, worst);
        off += worst > 1;
    }
    e.rmse = std::sqrt(sum / double(image.rgb.size()));
    e.percent_off = 100.0 * double(off) / double(image.rgb.size() / 3);
    return e;
}

struct Config {
    std::string name, precision, kernels, path;
    int spp = 1, depth = rt::max_recursion_depth, threads = 1;
    std::function<rt::Image(const rt::Scene&)> render;
};

std::vector<Config> configs(int threads) {
    auto fast = [threads](int spp, int depth) {
        return [=](const rt::Scene& s) {
            rt::RenderOptions o;
            o.threads = threads, o.samples_per_pixel = spp, o.max_depth = depth;
            return rt::render(s, o);
        };
    };
    std::vector<Config> list;
    for (int spp : {1, 4, 16, 64})
        list.push_back({"fast " + std::to_string(spp) + " spp", "double", "reference", "fast", spp, 5, threads, fast(spp, 5)});
    for (int depth = 1; depth <= 4; ++depth)
        list.push_back({"fast depth " + std::to_string(depth), "double", "reference", "fast", 1, depth, threads, fast(1, depth)});
    list.push_back({"brute force", "double", "reference", "brute", 1, 5, 1, [](const rt::Scene& s) {
                        rt::RenderOptions o;
                        o.threads = 1, o.accelerate = false;
                        return rt::render(s, o);
                    }});
    list.push_back({"bench double naive", "double", "naive", "bench", 1, 5, 1,
                    [](const rt::Scene& s) { return rt::bench::PrecisionTracer<double, false>(s).render(); }});
    list.push_back({"bench double robust", "double", "robust", "bench", 1, 5, 1,
                    [](const rt::Scene& s) { return rt::bench::PrecisionTracer<double, true>(s).render(); }});
    list.push_back({"bench float naive", "float", "naive", "bench", 1, 5, 1,
                    [](const rt::Scene& s) { return rt::bench::PrecisionTracer<float, false>(s).render(); }});
    list.push_back({"bench float robust", "float", "robust", "bench", 1, 5, 1,
                    [](const rt::Scene& s) { return rt::bench::PrecisionTracer<float, true>(s).render(); }});
    return list;
}

double seconds_of(const std::function<void()>& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

rt::Scene make(const StressScene& s, int width) {
    rt::Scene scene = rt::find_scene(s.base)->make({.count = s.count, .seed = 1});
    scene.camera = scene.camera.with_resolution(width, width * 3 / 4);
    if (s.scale != 1.0 || !(s.offset == rt::Vec3{0, 0, 0})) scene = rt::transformed(scene, s.scale, s.offset);
    return scene;
}

Settings parse(int argc, char** argv) {
    Settings s;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        auto value = [&]() -> std::string {
            if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++k];
        };
        if (a == "-o") s.output = value();
        else if (a == "--width") s.width = int(rt::cli::parse_integer(a, value(), 4, 4096));
        else if (a == "--truth-spp") s.truth_spp = int(rt::cli::parse_integer(a, value(), 1, 65536));
        else if (a == "--runs") s.runs = int(rt::cli::parse_integer(a, value(), 1, 100));
        else if (a == "--threads") s.threads = int(rt::cli::parse_integer(a, value(), 1, 1024));
        else if (a == "--smoke") s.smoke = true, s.width = 32, s.truth_spp = 4, s.runs = 1;
        else throw std::invalid_argument("unknown argument '" + a + "'");
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const Settings settings = parse(argc, argv);
        std::vector<StressScene> scenes;
        for (const char* name : {"example1", "example2", "example3", "example4", "example5", "main"})
            scenes.push_back({name, name});
        scenes.push_back({"random1000", "random", 1000});
        scenes.push_back({"main far (offset 1e5)", "main", 1000, 1.0, {1e5, -1e5, 1e5}});
        scenes.push_back({"main tiny (scale 1e-4)", "main", 1000, 1e-4, {0, 0, 0}});
        if (settings.smoke) scenes.resize(2);

        std::ofstream csv(settings.output);
        csv << "scene,config,precision,kernels,path,spp,depth,threads,seconds,rmse,largest_error,percent_off_by_more_than_1\n";
        for (const StressScene& s : scenes) {
            const rt::Scene scene = make(s, settings.width);
            rt::RenderOptions truth_options;
            truth_options.threads = settings.threads;
            truth_options.samples_per_pixel = settings.truth_spp;
            truth_options.seed = 1024;  // other samples than any configuration's
            std::cerr << s.name << ": ground truth (" << settings.truth_spp << " spp) ... " << std::flush;
            const rt::Image truth = rt::render(make({s.base, s.base, s.count}, settings.width), truth_options);
            std::cerr << "done\n";
            for (const Config& c : configs(settings.threads)) {
                rt::Image image;
                std::vector<double> times;
                const double first = seconds_of([&] { image = c.render(scene); });  // warm-up
                for (int r = 0; r < settings.runs; ++r) times.push_back(seconds_of([&] { image = c.render(scene); }));
                if (settings.runs == 1 && first < times[0]) times[0] = first;
                std::sort(times.begin(), times.end());
                const double median = times[times.size() / 2];
                const Errors e = compare(image, truth);
                char row[512];
                std::snprintf(row, sizeof row, "\"%s\",\"%s\",%s,%s,%s,%d,%d,%d,%.6f,%.4f,%d,%.4f\n", s.name.c_str(),
                              c.name.c_str(), c.precision.c_str(), c.kernels.c_str(), c.path.c_str(), c.spp, c.depth,
                              c.threads, median, e.rmse, e.largest, e.percent_off);
                csv << row;
                std::cerr << "  " << row;
            }
        }
        if (!csv) throw std::runtime_error("cannot write " + settings.output);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
