#include "tools/render/render_args.h"

#include <stdexcept>

#include "core/image.h"
#include "tools/cli/args.h"

namespace rt::cli {

RenderArgs parse_render_args(const std::vector<std::string>& args) {
    RenderArgs o;
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        auto value = [&]() -> const std::string& {
            if (k + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
            return args[++k];
        };
        if (a == "-h" || a == "--help") o.help = true;
        else if (a == "--version") o.version = true;
        else if (a == "--list") o.list = true;
        else if (a == "-o" || a == "--output") o.output = value();
        else if (a == "--width") o.width = int(parse_integer(a, value(), 1, max_image_side));
        else if (a == "--height") o.height = int(parse_integer(a, value(), 1, max_image_side));
        else if (a == "--threads") o.threads = int(parse_integer(a, value(), 1, 1024));
        else if (a == "--spp") o.samples_per_pixel = int(parse_integer(a, value(), 1, 65536));
        else if (a == "--brute-force") o.brute_force = true;
        else if (a == "--grid") o.grid = true;
        else if (a == "--compare") o.compare = true;
        else if (a == "--open") o.open = true;
        else if (a == "--scale") o.scale = parse_number(a, value());
        else if (a == "--offset") o.offset = parse_vector(a, value());
        else if (a == "--count") o.params.count = parse_integer(a, value(), 1, 10'000'000);
        else if (a == "--seed") o.params.seed = unsigned(parse_integer(a, value(), 0, 4294967295LL));
        else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option '" + a + "' (see --help)");
        else if (o.scene.empty()) o.scene = a;
        else throw std::invalid_argument("more than one scene given: '" + o.scene + "' and '" + a + "'");
    }
    if (!(o.scale > 0.0)) throw std::invalid_argument("--scale must be > 0");
    if (o.brute_force && o.grid) throw std::invalid_argument("--grid and --brute-force are two searches: choose one");
    if (o.brute_force && o.threads > 1)
        throw std::invalid_argument("--brute-force renders with one thread; leave out --threads");
    return o;
}

}  // namespace rt::cli
