// Image comparison and the pictures made from it.
#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>

#include "grader/images/image_compare.h"

using namespace rt::grader;

namespace {

rt::Image flat(int w, int h, std::uint8_t value) {
    rt::Image image(w, h);
    std::fill(image.rgb.begin(), image.rgb.end(), value);
    return image;
}

}  // namespace

TEST_SUITE("image comparison") {
    TEST_CASE("counts pixels beyond the levels, finds the largest difference") {
        const rt::Image reference = flat(10, 10, 100);
        rt::Image student = reference;
        student.pixel(0, 0)[0] = 102;  // within 2 levels
        student.pixel(1, 1)[2] = 103;  // 3 levels: beyond
        student.pixel(2, 2)[1] = 0;    // 100 levels
        const Comparison c = compare_images(student, reference, {2, 1});
        CHECK(c.any_difference == 3);
        CHECK(c.differing == 2);
        CHECK(c.largest == 100);
        CHECK_FALSE(c.passed);  // 2 pixels beyond, 1 allowed
        CHECK(compare_images(student, reference, {2, 2}).passed);
        CHECK(compare_images(reference, reference, {0, 0}).passed);
    }

    TEST_CASE("images of different sizes cannot be compared") {
        CHECK_THROWS_AS(compare_images(flat(2, 2, 0), flat(2, 3, 0), {0, 0}), std::invalid_argument);
    }

    TEST_CASE("the difference picture: dimmed reference where equal, heat where not") {
        const rt::Image reference = flat(4, 1, 200);
        rt::Image student = reference;
        student.pixel(0, 1)[0] = 201;  // 1 level
        student.pixel(0, 2)[0] = 0;    // 200 levels
        const rt::Image d = difference_picture(student, reference);
        CHECK(d.pixel(0, 0)[0] == 50);
        CHECK(d.pixel(0, 0)[1] == 50);
        const std::uint8_t* small = d.pixel(0, 1);
        const std::uint8_t* large = d.pixel(0, 2);
        CHECK(small[2] > small[0]);  // dark blue
        CHECK(large[0] > 200);       // yellow-white
        CHECK(large[1] > 150);
    }

    TEST_CASE("the strip: three pictures side by side") {
        const rt::Image a = flat(5, 3, 10), b = flat(5, 3, 20), c = flat(5, 3, 30);
        const rt::Image strip = side_by_side(a, b, c);
        CHECK(strip.width == 3 * 5 + 2 * 4);
        CHECK(strip.height == 3);
        CHECK(strip.pixel(2, 0)[0] == 10);
        CHECK(strip.pixel(2, 9)[0] == 20);
        CHECK(strip.pixel(2, 18)[0] == 30);
        CHECK(strip.pixel(0, 6)[0] == 128);  // the gap
    }

    TEST_CASE("the tolerance in force is the measured one") {
        CHECK(image_tolerance.levels >= 1);
        CHECK(image_tolerance.pixels >= 1);
        CHECK(image_tolerance.pixels < 320 * 240 / 100);  // never 1 % of the picture
    }
}
