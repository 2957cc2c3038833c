// primer.cpp: a first C++ program with the vectors of the ray tracer.
#include <iostream>  // std::cout, for printing

#include "core/vec3.h"  // rt::Vec3 and its operations

// A function: takes a vector, gives back a number.
double squared_length(const rt::Vec3& a) {
    return rt::dot(a, a);
}

// A struct: data (the members m and r) and a member function that uses them.
struct Ball {
    rt::Vec3 m;  // centre
    double r;    // radius

    double volume() const {
        return 4.0 / 3.0 * rt::pi * r * r * r;
    }
};

int main() {
    std::cout << "Hello World\n";

    // Vectors and what you can do with them.
    const rt::Vec3 v{1.0, 2.0, 3.0};
    const rt::Vec3 w{4.0, 5.0, 6.0};
    std::cout << "w - 2v    = " << w - 2.0 * v << "\n";
    std::cout << "v . w     = " << rt::dot(v, w) << "\n";
    std::cout << "v x w     = " << rt::cross(v, w) << "\n";
    std::cout << "|v|       = " << rt::norm(v) << "\n";
    std::cout << "v / |v|   = " << rt::normalize(v) << "\n";
    std::cout << "|v|^2     = " << squared_length(v) << "\n";

    // A loop over the three components, and a decision.
    for (int i = 0; i < 3; ++i) {
        if (v[i] > 1.5) {
            std::cout << "component " << i << " is " << v[i] << ", more than 1.5\n";
        } else {
            std::cout << "component " << i << " is " << v[i] << "\n";
        }
    }

    // A ball around (0, 0, 1) with radius 2.
    const Ball ball{{0.0, 0.0, 1.0}, 2.0};
    std::cout << "centre: " << ball.m << "\n";
    std::cout << "radius: " << ball.r << "\n";
    std::cout << "volume: " << ball.volume() << "\n";
    return 0;
}
