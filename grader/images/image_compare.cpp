#include "grader/images/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rt::grader {

// How the tolerance was chosen (bench/grader_tolerance.sh measures it again;
// the numbers are in grader/references/README.md), at 320 x 240 pixels:
//  - 15 correct alternative solutions (half-b and stable quadratics, the
//    geometric sphere test, other box normals, reflection formulas in another
//    order, ...) differ from the reference on 0 pixels in all six scenes.
//  - Builds may differ by rounding: another libm's exp() in the exposure, or a
//    more robust sphere formula, moves a channel across a floor() boundary,
//    which is a difference of 1 level. So 1 level is never counted.
//  - A few pixels beyond that are allowed for silhouettes and chessboard edges
//    that another correct formula may round to the other side.
//  - The wrong solutions that change a picture at all change at least 125
//    pixels by more than 1 level (Box::get_normal with ==, seen in main).
const ImageTolerance image_tolerance{1, 20};

namespace {

int pixel_difference(const std::uint8_t* a, const std::uint8_t* b) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
    return worst;
}

void check_same_size(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("the images to compare differ in size");
}

// Dark blue -> purple -> red -> yellow -> white, on a logarithmic scale so
// that a difference of one level is as visible as one of a hundred.
void heat_colour(int difference, std::uint8_t* out) {
    const double x = std::log2(double(difference)) / 8.0;  // 1 level -> 0, 255 levels -> ~1
    const double stops[5][3] = {{40, 40, 160}, {160, 40, 200}, {230, 30, 30}, {255, 220, 0}, {255, 255, 255}};
    const double position = std::clamp(x, 0.0, 1.0) * 4.0;
    const int k = std::min(3, int(position));
    const double f = position - k;
    for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(stops[k][c] + f * (stops[k + 1][c] - stops[k][c])));
}

}  // namespace

Comparison compare_images(const Image& student, const Image& reference, const ImageTolerance& tolerance) {
    check_same_size(student, reference);
    Comparison result;
    for (std::size_t k = 0; k < student.rgb.size(); k += 3) {
        const int d = pixel_difference(&student.rgb[k], &reference.rgb[k]);
        if (d > 0) ++result.any_difference;
        if (d > tolerance.levels) ++result.differing;
        result.largest = std::max(result.largest, d);
    }
    result.passed = result.differing <= tolerance.pixels;
    return result;
}

Image difference_picture(const Image& student, const Image& reference) {
    check_same_size(student, reference);
    Image picture(student.width, student.height);
    for (std::size_t k = 0; k < student.rgb.size(); k += 3) {
        const int d = pixel_difference(&student.rgb[k], &reference.rgb[k]);
        if (d > 0) {
            heat_colour(d, &picture.rgb[k]);
        } else {
            for (int c = 0; c < 3; ++c) picture.rgb[k + std::size_t(c)] = std::uint8_t(reference.rgb[k + std::size_t(c)] / 4);
        }
    }
    return picture;
}

Image side_by_side(const Image& student, const Image& reference, const Image& difference) {
    check_same_size(student, reference);
    check_same_size(student, difference);
    const int gap = 4;
    Image strip(3 * student.width + 2 * gap, student.height);
    std::fill(strip.rgb.begin(), strip.rgb.end(), std::uint8_t(128));
    const Image* parts[3] = {&student, &reference, &difference};
    for (int p = 0; p < 3; ++p)
        for (int i = 0; i < student.height; ++i)
            std::copy_n(parts[p]->pixel(i, 0), std::size_t(student.width) * 3, strip.pixel(i, p * (student.width + gap)));
    return strip;
}

}  // namespace rt::grader
