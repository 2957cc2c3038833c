// Das durchgerechnete Beispiel der Szenen-Seite (exercises/de/09-szenen.md):
// ein Schneemann mit Hut auf verschneitem Boden, daneben eine Spiegelkugel.
#include "core/scene_registry.h"

RT_SCENE(meine_erste_szene, "ein Schneemann und eine Spiegelkugel (Beispiel der Szenen-Seite)") {
    // Die Kamera steht bei (-9, -3, 2.5) und schaut auf den Bauch des Schneemanns.
    rt::Scene scene(rt::Camera({-9.0, -3.0, 2.5}, {0.0, 0.0, 1.5}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;        // die Farben so lassen, wie die Shader sie berechnen
    scene.add_light({-4.0, -6.0, 8.0});  // eine Lampe, hoch oben links

    // Der Boden: die Ebene z = 0 (n = (0, 0, 1), d = 0), bläulich weisser Schnee.
    const rt::Vec3 schnee{0.9, 0.95, 1.0};
    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = schnee, .ambient = 0.2, .diffuse = 0.8}));

    // Der Schneemann: drei weisse Kugeln übereinander.
    const rt::Object weisser_schnee{.color = {1.0, 1.0, 1.0}, .ambient = 0.2, .diffuse = 0.8};
    scene.add(rt::Sphere({0.0, 0.0, 0.8}, 0.8, weisser_schnee));
    scene.add(rt::Sphere({0.0, 0.0, 1.9}, 0.55, weisser_schnee));
    scene.add(rt::Sphere({0.0, 0.0, 2.7}, 0.38, weisser_schnee));

    // Sein Hut: ein Quader von der Ecke (-0.3, -0.3, 3.0) bis zur Ecke (0.3, 0.3, 3.5).
    const rt::Vec3 dunkelgrau{0.15, 0.15, 0.15};
    scene.add(rt::Box({-0.3, -0.3, 3.0}, {0.3, 0.3, 3.5}, {.color = dunkelgrau, .ambient = 0.2, .diffuse = 0.8}));

    // Eine Spiegelkugel: ein wenig eigene Farbe, vor allem Spiegelung.
    scene.add(rt::Sphere({-1.5, -2.0, 0.6}, 0.6, {.color = {1.0, 1.0, 1.0}, .ambient = 0.1, .reflection = 0.9}));

    // Der Himmel: eine Ebene weit hinter dem Schneemann, der Kamera zugewandt
    // (n zeigt nach -x), nur in ihrer eigenen Farbe (ambient 1, kein diffuses Licht).
    const rt::Vec3 himmel{0.55, 0.75, 1.0};
    scene.add(rt::Plane({-1.0, 0.0, 0.0}, 30.0, {.color = himmel, .ambient = 1.0}));
    return scene;
}
