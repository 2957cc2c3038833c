// numerics-bench: the stress suite with 1e6 trials per case, and the six
// scenes rendered at every scale, written as CSV (bench/numerics/results/).
//
//   numerics-bench [--trials N] [--seed S] [--out DIR] [--machine TAG] [--no-kernels] [--no-renders]
//   numerics-bench --render-times [--out DIR]   (median render time per scene)
//   numerics-bench --kernel-times [--trials N]  (kernels side by side, medians of 11 rounds)
//
// Built twice: numerics-bench links reference/ (and also runs the kernel
// cases for the naive and robust formulas in float, double, long double);
// numerics-bench-naive links the tutorial's formulas (bench/numerics/naive/)
// and runs the scene cases and renders with them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "grader/robustness/stress/compared_kernels.h"
#include "grader/robustness/stress/stress.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "tools/cli/args.h"

namespace {

struct Placement {
    double scale;
    rt::Vec3 offset;
};

const Placement placements[] = {
    {1e-6, {0, 0, 0}}, {1e-3, {0, 0, 0}}, {1e3, {0, 0, 0}},   {1e6, {0, 0, 0}},  {1.0, {1e6, 1e6, 1e6}},
    {1.0, {-1e6, 3e5, -1e6}}, {1e6, {1e6, 1e6, 1e6}}, {1.0, {1e8, 1e8, 1e8}}, {1e-3, {1e3, 1e3, 1e3}},
};

// Every scene at every placement, 640 x 480, compared with its own render at
// scale 1 (same build).
void scale_renders(std::ostream& csv, const std::string& build) {
    for (const rt::SceneInfo& info : rt::all_scenes()) {
        if (info.name == "random") continue;
        const rt::Scene scene = info.make({});
        const rt::Image base = rt::render(scene);
        for (const Placement& at : placements) {
            rt::RenderStats stats;
            const auto start = std::chrono::steady_clock::now();
            const rt::Image moved = rt::render(rt::transformed(scene, at.scale, at.offset), {}, &stats);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            long long differ = 0;
            int largest = 0;
            for (std::size_t k = 0; k < base.rgb.size(); k += 3) {
                int worst = 0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(base.rgb[k + c]) - int(moved.rgb[k + c])));
                differ += worst > 0;
                largest = std::max(largest, worst);
            }
            const double percent = 100.0 * double(differ) / double(base.width * base.height);
            csv << build << ',' << info.name << ',' << at.scale << ",\"" << at.offset.x << ' ' << at.offset.y << ' '
                << at.offset.z << "\"," << differ << ',' << percent << ',' << largest << ',' << stats.nan_pixels << ','
                << seconds << ',' << (percent <= 0.01 && stats.nan_pixels == 0 ? "yes" : "no") << '\n';
            std::printf("%-9s %-9s scale %-6g offset (%g, %g, %g): %lld pixels differ (%.4f %%)\n", build.c_str(),
                        info.name.c_str(), at.scale, at.offset.x, at.offset.y, at.offset.z, differ, percent);
        }
    }
}

// Median time of 7 renders of each scene at 640 x 480 (one thread: the
// numbers compare kernels, not cores), for the image-level comparison.
void render_times(std::ostream& csv, const std::string& build) {
    for (const rt::SceneInfo& info : rt::all_scenes()) {
        if (info.name == "random") continue;
        const rt::Scene scene = info.make({});
        std::vector<double> seconds;
        rt::RenderOptions options;
        options.threads = 1;
        for (int k = 0; k < 7; ++k) {
            const auto start = std::chrono::steady_clock::now();
            rt::render(scene, options);
            seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(seconds.begin(), seconds.end());
        csv << build << ',' << info.name << ',' << seconds[3] << ',' << seconds.front() << '\n';
        std::printf("%-9s %-9s median %.4f s (min %.4f s)\n", build.c_str(), info.name.c_str(), seconds[3], seconds.front());
    }
}

std::ofstream open_csv(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out.precision(6);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        rt::stress::Options options;
        options.trials = 1000000;
        options.timing = true;
        std::string out_dir = ".", machine;
        bool renders = true, kernels = true, only_times = false, only_kernel_times = false;
        for (int k = 1; k < argc; ++k) {
            const std::string a = argv[k];
            auto value = [&]() -> std::string {
                if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++k];
            };
            if (a == "--trials") options.trials = rt::cli::parse_integer(a, value(), 1, 100000000);
            else if (a == "--seed") options.seed = std::uint64_t(rt::cli::parse_integer(a, value(), 0, 1LL << 40));
            else if (a == "--out") out_dir = value();
            else if (a == "--machine") machine = value();  // a tag for the CSV's first column
            else if (a == "--no-renders") renders = false;
            else if (a == "--no-kernels") kernels = false;
            else if (a == "--render-times") only_times = true;
            else if (a == "--kernel-times") only_kernel_times = true;
            else throw std::invalid_argument("unknown option '" + a + "'");
        }
        const std::string build = RT_IMPLEMENTATION;
        if (!rt::stress::oracle_available()) {
            std::cerr << "numerics-bench: no type wider than double here (" << rt::stress::oracle_type() << ")\n";
            return 1;
        }
        if (only_kernel_times) {
            // Double-precision kernels side by side; float and long double too.
            const std::vector<rt::stress::Kernels> sets = {
                rt::stress::naive_kernels(53), rt::stress::robust_kernels(53), rt::stress::linked_kernels("reference"),
                rt::stress::naive_kernels(24), rt::stress::robust_kernels(24), rt::stress::naive_kernels(64),
                rt::stress::robust_kernels(64)};
            std::ofstream csv = open_csv(out_dir + "/kernel-times.csv");
            csv << "case";
            for (const auto& k : sets) csv << ",ns " << k.name;
            csv << ",robust/naive (double)\n";
            for (const rt::stress::CaseTiming& t : rt::stress::time_kernel_cases(sets, options)) {
                csv << '"' << t.name << '"';
                for (double ns : t.ns_per_test) csv << ',' << ns;
                csv << ',' << t.ns_per_test[1] / t.ns_per_test[0] << '\n';
                std::printf("%-18s naive %.1f ns, robust %.1f ns, reference %.1f ns: ratio %.2f\n", t.name.c_str(),
                            t.ns_per_test[0], t.ns_per_test[1], t.ns_per_test[2], t.ns_per_test[1] / t.ns_per_test[0]);
            }
            return 0;
        }
        if (only_times) {
            std::ofstream csv = open_csv(out_dir + "/render-times-" + build + ".csv");
            csv << "build,scene,median_seconds,min_seconds\n";
            render_times(csv, build);
            return 0;
        }
        if (build == "reference" && kernels) {
            std::ofstream csv = open_csv(out_dir + "/kernels.csv");
            rt::stress::write_csv_header(csv);
            std::vector<rt::stress::Kernels> sets = {
                rt::stress::naive_kernels(24), rt::stress::robust_kernels(24), rt::stress::naive_kernels(53),
                rt::stress::robust_kernels(53), rt::stress::linked_kernels("reference (linked)")};
            if (std::string(rt::stress::oracle_type()) == "__float128")
                sets.push_back(rt::stress::naive_kernels(64)), sets.push_back(rt::stress::robust_kernels(64));
            for (const rt::stress::Kernels& k : sets) {
                const rt::stress::Report report = rt::stress::run_kernel_cases(k, options);
                rt::stress::write_csv(csv, report, machine);
                std::cout << rt::stress::explain(report) << std::flush;
            }
        }
        {
            std::ofstream csv = open_csv(out_dir + "/scenes-" + build + ".csv");
            rt::stress::write_csv_header(csv);
            const rt::stress::Report report = rt::stress::run_scene_cases(build, options);
            rt::stress::write_csv(csv, report, machine);
            std::cout << rt::stress::explain(report) << std::flush;
        }
        if (renders) {
            std::ofstream csv = open_csv(out_dir + "/scales-" + build + ".csv");
            csv << "build,scene,scale,offset,pixels_differing,percent,largest_difference,nan_pixels,seconds,within_0.01_percent\n";
            scale_renders(csv, build);
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    }
}
