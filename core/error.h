// The errors the engine reports. Library code throws these documented
// exceptions; only the programs (render, grader, tests) print them and exit.
#pragma once

#include <stdexcept>
#include <string>

namespace rt {

// Base class: every error the engine throws on purpose.
struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A scene that cannot be rendered: a radius <= 0, a zero plane normal, a box
// whose corners are the wrong way round, a camera that looks at itself, ...
struct SceneError : Error {
    using Error::Error;
};

// A PNG file that cannot be read or written, or an image of impossible size.
struct ImageError : Error {
    using Error::Error;
};

}  // namespace rt
