// primer.cpp: ein erstes C++-Programm mit den Vektoren des Raytracers.
#include <iostream>  // std::cout, zum Ausgeben

#include "core/vec3.h"  // rt::Vec3 und seine Operationen

// Eine Funktion: nimmt einen Vektor, gibt eine Zahl zurück.
double squared_length(const rt::Vec3& a) {
    return rt::dot(a, a);
}

// Ein struct: Daten (die Member m und r) und eine Member-Funktion, die sie braucht.
struct Ball {
    rt::Vec3 m;  // Mittelpunkt
    double r;    // Radius

    double volume() const {
        return 4.0 / 3.0 * rt::pi * r * r * r;
    }
};

int main() {
    std::cout << "Hallo Welt\n";

    // Vektoren und was man mit ihnen machen kann.
    const rt::Vec3 v{1.0, 2.0, 3.0};
    const rt::Vec3 w{4.0, 5.0, 6.0};
    std::cout << "w - 2v    = " << w - 2.0 * v << "\n";
    std::cout << "v . w     = " << rt::dot(v, w) << "\n";
    std::cout << "v x w     = " << rt::cross(v, w) << "\n";
    std::cout << "|v|       = " << rt::norm(v) << "\n";
    std::cout << "v / |v|   = " << rt::normalize(v) << "\n";
    std::cout << "|v|^2     = " << squared_length(v) << "\n";

    // Eine Schleife über die drei Komponenten, und eine Fallunterscheidung.
    for (int i = 0; i < 3; ++i) {
        if (v[i] > 1.5) {
            std::cout << "Komponente " << i << " ist " << v[i] << ", mehr als 1.5\n";
        } else {
            std::cout << "Komponente " << i << " ist " << v[i] << "\n";
        }
    }

    // Eine Kugel um (0, 0, 1) mit Radius 2.
    const Ball ball{{0.0, 0.0, 1.0}, 2.0};
    std::cout << "Mittelpunkt: " << ball.m << "\n";
    std::cout << "Radius:      " << ball.r << "\n";
    std::cout << "Volumen:     " << ball.volume() << "\n";
    return 0;
}
