// Comparing a student's render with the reference image, and the pictures
// that show the student where the two differ.
#pragma once

#include "core/image.h"

namespace rt::grader {

// An image passes if at most `pixels` pixels differ from the reference by
// more than `levels` (of 255) in some channel. The numbers are measured:
// see image_compare.cpp.
struct ImageTolerance {
    int levels;
    long long pixels;
};
extern const ImageTolerance image_tolerance;

struct Comparison {
    long long differing = 0;        // pixels beyond the tolerance's levels
    long long any_difference = 0;   // pixels that differ at all
    int largest = 0;                // the largest channel difference
    bool passed = false;
};

// Both images must have the same size.
Comparison compare_images(const Image& student, const Image& reference, const ImageTolerance& tolerance);

// A heat map of the per-pixel difference: equal pixels show the reference
// dimmed to a quarter, differences glow from dark blue (1 level) through red
// to yellow and white (255 levels).
Image difference_picture(const Image& student, const Image& reference);

// student | reference | difference, side by side with a grey gap.
Image side_by_side(const Image& student, const Image& reference, const Image& difference);

}  // namespace rt::grader
