// The message catalogue: every sentence of the grader in English and in
// Swiss German (which writes "ss", never the sharp s). Keys:
//   exNN.title, exNN.<check>       the exercise and the titles of its checks
//   exNN.given, ...                how a check describes its input
//   exNN.hint.<mistake>            a hint aimed at one likely mistake
//   common.*, ui.*, ref.*, teacher.*, signal.*   the rest of the grader
// Placeholders in braces ({got}) are filled in by tr().
#include "grader/messages.h"

namespace rt::grader {

const std::vector<CatalogueEntry>& catalogue() {
    static const std::vector<CatalogueEntry> entries = {
        // ---- shared by the checks -------------------------------------------------------------
        {"common.no_hit", "rt::inf (no hit)", "rt::inf (kein Treffer)"},
        {"common.expected_got", "expected {expected}, got {got}", "erwartet {expected}, erhalten {got}"},
        {"common.random_case", "random case {index} of {count} (--seed {seed})", "Zufallsfall {index} von {count} (--seed {seed})"},
        {"common.stub_answer", "{function} returns {value} for every input, as the unchanged stub does",
         "{function} gibt für jede Eingabe {value} zurück, wie die unveränderte Vorlage"},
        {"common.hint.none", "", ""},
        {"common.hint.crash",
         "Look for what can go wrong in your code: an index outside an array, a pointer that points nowhere, a recursion that never ends.",
         "Suche, was in deinem Code schiefgehen kann: ein Index ausserhalb eines Arrays, ein Zeiger, der ins Leere zeigt, eine Rekursion, die nie endet."},
        {"common.hint.timeout",
         "Your code did not finish in time: look for a loop whose condition never becomes false, or a recursion that never ends.",
         "Dein Code wurde nicht rechtzeitig fertig: suche eine Schleife, deren Bedingung nie falsch wird, oder eine Rekursion, die nie endet."},
        {"common.hint.exception",
         "Nothing caught this exception. If your own code throws it, return a value instead (rt::inf for \"no hit\").",
         "Niemand hat diese Ausnahme abgefangen. Wirft dein eigener Code sie, gib stattdessen einen Wert zurück (rt::inf für «kein Treffer»)."},
        {"common.hint.exit", "Your code ended the whole program (exit?). A function returns its value instead.",
         "Dein Code hat das ganze Programm beendet (exit?). Eine Funktion gibt stattdessen ihren Wert zurück."},
        {"common.hint.bad_colour",
         "A NaN colour usually comes from normalising the zero vector, from 0/0 or from the square root of a negative number; an infinite one from dividing by 0. NaN pixels are magenta in your picture.",
         "Eine NaN-Farbe kommt meist vom Normieren des Nullvektors, von 0/0 oder von der Wurzel einer negativen Zahl; eine unendliche vom Teilen durch 0. NaN-Pixel sind in deinem Bild magenta."},
        {"common.hint.image",
         "Look at the difference picture: where it glows, your picture differs from the reference. Compare the region with the checks of the exercises that draw it.",
         "Schau dir das Unterschiedsbild an: wo es leuchtet, weicht dein Bild von der Referenz ab. Vergleiche diese Stelle mit den Prüfungen der Aufgaben, die sie zeichnen."},

        // ---- exercise 2: Sphere::intersect ---------------------------------------------------------
        {"ex02.title", "where a ray enters a sphere", "wo ein Strahl in eine Kugel eintritt"},
        {"ex02.implemented", "Sphere::intersect is implemented", "Sphere::intersect ist programmiert"},
        {"ex02.head_on", "hits at a known t", "Treffer bei bekanntem t"},
        {"ex02.long_w", "w need not have length 1", "w muss nicht die Länge 1 haben"},
        {"ex02.miss", "rays that pass the sphere by", "Strahlen, die an der Kugel vorbeigehen"},
        {"ex02.behind", "a sphere behind the ray", "eine Kugel hinter dem Strahl"},
        {"ex02.inside", "rays that start inside the sphere", "Strahlen, die in der Kugel beginnen"},
        {"ex02.surface", "rays that start on the surface", "Strahlen, die auf der Oberfläche beginnen"},
        {"ex02.tangent", "a tangent ray", "ein Tangentialstrahl"},
        {"ex02.random_hits", "random rays that enter the sphere", "zufällige Strahlen, die in die Kugel eintreten"},
        {"ex02.random_misses", "random rays that miss", "zufällige Strahlen, die vorbeigehen"},
        {"ex02.random_inside", "random rays from inside", "zufällige Strahlen von innen"},
        {"ex02.random_behind", "random spheres behind the ray", "zufällige Kugeln hinter dem Strahl"},
        {"ex02.random_reflections", "random rays leaving the surface", "zufällige Strahlen, die die Oberfläche verlassen"},
        {"ex02.given", "sphere m = {m}, r = {r}; ray v = {v}, w = {w}", "Kugel m = {m}, r = {r}; Strahl v = {v}, w = {w}"},
        {"ex02.tangent_answer", "rt::inf or t = 6 (the ray touches the sphere at (5, 0, 2))",
         "rt::inf oder t = 6 (der Strahl berührt die Kugel in (5, 0, 2))"},
        {"ex02.hint.not_implemented",
         "Exercise 2 is not implemented yet: replace the line after TODO(ex02) in sphere.cpp with your code. (If you have written code, it never finds a hit: check the test of the discriminant.)",
         "Aufgabe 2 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex02) in sphere.cpp durch deinen Code. (Hast du schon Code geschrieben, findet er nie einen Treffer: prüfe den Test der Diskriminante.)"},
        {"ex02.hint.nan",
         "You return NaN (not a number). It comes from the square root of a negative number or from 0/0: test the discriminant before taking its root, and return rt::inf when it is negative.",
         "Du gibst NaN (keine Zahl) zurück. Das kommt von der Wurzel einer negativen Zahl oder von 0/0: teste die Diskriminante, bevor du die Wurzel ziehst, und gib rt::inf zurück, wenn sie negativ ist."},
        {"ex02.hint.not_positive",
         "You return a t <= 0: that point lies behind the start v of the ray (or is v itself). Only t > 0 counts: if t0 is not > 0, look at t1, and if neither fits, return rt::inf.",
         "Du gibst ein t <= 0 zurück: dieser Punkt liegt hinter dem Startpunkt v des Strahls (oder ist v selbst). Nur t > 0 zählt: ist t0 nicht > 0, schau t1 an, und passt keine Lösung, gib rt::inf zurück."},
        {"ex02.hint.zero_for_miss",
         "You return 0 where the ray misses. \"No hit\" is rt::inf: the renderer keeps the smallest t, and 0 would beat every real hit.",
         "Du gibst 0 zurück, wo der Strahl nichts trifft. «Kein Treffer» ist rt::inf: der Renderer nimmt das kleinste t, und 0 wäre kleiner als jeder echte Treffer."},
        {"ex02.hint.missed",
         "The ray does enter the sphere, but you report no hit. Check the test of the discriminant: the line meets the sphere when b² - 4ac >= 0. Check also that you accept t0 when t0 > 0.",
         "Der Strahl tritt in die Kugel ein, aber du meldest keinen Treffer. Prüfe den Test der Diskriminante: die Gerade trifft die Kugel, wenn b² - 4ac >= 0 ist. Prüfe auch, ob du t0 nimmst, wenn t0 > 0 ist."},
        {"ex02.hint.discriminant",
         "This line passes the sphere by (b² - 4ac < 0), yet you report a hit. Check the discriminant b·b - 4·a·c with a = w·w, b = 2 w·(v - m), c = |v - m|² - r²; when it is negative, return rt::inf.",
         "Diese Gerade geht an der Kugel vorbei (b² - 4ac < 0), trotzdem meldest du einen Treffer. Prüfe die Diskriminante b·b - 4·a·c mit a = w·w, b = 2 w·(v - m), c = |v - m|² - r²; ist sie negativ, gib rt::inf zurück."},
        {"ex02.hint.self_hit",
         "A ray that leaves the surface outwards (like a reflected ray) hits its own sphere again at a tiny t: rounding puts one root a little above 0. Count only the root where the ray enters the sphere, (v + t w - m)·w < 0; a small epsilon does not work at every scale.",
         "Ein Strahl, der die Oberfläche nach aussen verlässt (wie ein reflektierter Strahl), trifft seine eigene Kugel bei einem winzigen t: wegen Rundung liegt eine Lösung knapp über 0. Zähle nur die Lösung, bei der der Strahl in die Kugel eintritt, (v + t w - m)·w < 0; ein kleines Epsilon passt nicht bei jeder Grösse."},
        {"ex02.hint.inside",
         "This ray starts inside the sphere. It leaves the sphere at t1 but never enters it, and a surface is hit only from outside: return rt::inf. Test whether the ray enters at t: (v + t w - m)·w < 0.",
         "Dieser Strahl beginnt in der Kugel. Er verlässt sie bei t1, tritt aber nie ein, und eine Fläche wird nur von aussen getroffen: gib rt::inf zurück. Teste, ob der Strahl bei t eintritt: (v + t w - m)·w < 0."},
        {"ex02.hint.far_root",
         "You return the far root t1, where the ray leaves the sphere. It enters at the smaller root t0 = (-b - sqrt(b² - 4ac)) / (2a): try that one first.",
         "Du gibst die grössere Lösung t1 zurück, wo der Strahl die Kugel verlässt. Er tritt bei der kleineren Lösung t0 = (-b - sqrt(b² - 4ac)) / (2a) ein: prüfe zuerst diese."},
        {"ex02.hint.forgot_a",
         "Your t is right only when |w| = 1. w need not be a unit vector: a = w·w belongs in the formula t = (-b ± sqrt(b² - 4ac)) / (2a).",
         "Dein t stimmt nur für |w| = 1. w muss kein Einheitsvektor sein: a = w·w gehört in die Formel t = (-b ± sqrt(b² - 4ac)) / (2a)."},
        {"ex02.hint.wrong_t",
         "The point v + t w for your t does not lie on the sphere. Check a = w·w, b = 2 w·(v - m), c = |v - m|² - r² and t = (-b ± sqrt(b² - 4ac)) / (2a).",
         "Der Punkt v + t w liegt für dein t nicht auf der Kugel. Prüfe a = w·w, b = 2 w·(v - m), c = |v - m|² - r² und t = (-b ± sqrt(b² - 4ac)) / (2a)."},
        {"ex02.hint.tangent",
         "A ray that only touches the sphere has one double root (the discriminant is 0): return it, or rt::inf.",
         "Ein Strahl, der die Kugel nur berührt, hat eine doppelte Lösung (die Diskriminante ist 0): gib sie zurück, oder rt::inf."},

        // ---- exercise 4: Sphere::get_normal --------------------------------------------------------
        {"ex04.title", "the outward normal of a sphere", "die äussere Normale einer Kugel"},
        {"ex04.implemented", "Sphere::get_normal is implemented", "Sphere::get_normal ist programmiert"},
        {"ex04.known_points", "normals at known points", "Normalen an bekannten Punkten"},
        {"ex04.large_sphere", "spheres with r other than 1", "Kugeln mit r ungleich 1"},
        {"ex04.off_origin", "a sphere far from the origin", "eine Kugel weit weg vom Ursprung"},
        {"ex04.random_points", "random points on random spheres", "zufällige Punkte auf zufälligen Kugeln"},
        {"ex04.given", "sphere m = {m}, r = {r}; point p = {p}", "Kugel m = {m}, r = {r}; Punkt p = {p}"},
        {"ex04.hint.not_implemented",
         "Exercise 4 is not implemented yet: replace the line after TODO(ex04) in sphere.cpp with your code.",
         "Aufgabe 4 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex04) in sphere.cpp durch deinen Code."},
        {"ex04.hint.nan", "Your normal contains NaN: normalising the zero vector gives 0/0. The normal at p is p - m, divided by its length.",
         "Deine Normale enthält NaN: den Nullvektor zu normieren ergibt 0/0. Die Normale in p ist p - m, geteilt durch seine Länge."},
        {"ex04.hint.zero", "You return the zero vector. The normal at p points from the centre m to p.",
         "Du gibst den Nullvektor zurück. Die Normale in p zeigt vom Mittelpunkt m zu p."},
        {"ex04.hint.inward", "Your normal points into the sphere. The outward normal points from the centre m to the point p: p - m, not m - p.",
         "Deine Normale zeigt in die Kugel hinein. Die äussere Normale zeigt vom Mittelpunkt m zum Punkt p: p - m, nicht m - p."},
        {"ex04.hint.not_normalised",
         "Your normal has the right direction but not length 1. Divide by its length: normalize(p - m), or (p - m) / r.",
         "Deine Normale hat die richtige Richtung, aber nicht die Länge 1. Teile durch ihre Länge: normalize(p - m) oder (p - m) / r."},
        {"ex04.hint.forgot_centre",
         "Your normal points from the origin to p. It must point from the centre m of the sphere to p: p - m.",
         "Deine Normale zeigt vom Ursprung zu p. Sie muss vom Mittelpunkt m der Kugel zu p zeigen: p - m."},
        {"ex04.hint.wrong", "This is not the outward unit normal, which is (p - m) / |p - m|.",
         "Das ist nicht die äussere Normale der Länge 1; diese ist (p - m) / |p - m|."},

        // ---- exercise 5: diffuse_shader -----------------------------------------------------------
        {"ex05.title", "the brightness of diffuse light (Lambert)", "die Helligkeit des diffusen Lichts (Lambert)"},
        {"ex05.implemented", "diffuse_shader is implemented", "diffuse_shader ist programmiert"},
        {"ex05.straight_on", "light falling straight on", "senkrecht einfallendes Licht"},
        {"ex05.known_angles", "light at known angles", "Licht unter bekannten Winkeln"},
        {"ex05.from_behind", "light from behind the surface", "Licht von hinter der Fläche"},
        {"ex05.grazing", "grazing light", "streifendes Licht"},
        {"ex05.random_directions", "random directions", "zufällige Richtungen"},
        {"ex05.given", "l = {l}, n = {n}", "l = {l}, n = {n}"},
        {"ex05.hint.not_implemented",
         "Exercise 5 is not implemented yet: replace the line after TODO(ex05) in shading.cpp with your code.",
         "Aufgabe 5 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex05) in shading.cpp durch deinen Code."},
        {"ex05.hint.nan", "You return NaN or an infinite number. l and n are unit vectors already: n·l is all you need.",
         "Du gibst NaN oder eine unendliche Zahl zurück. l und n sind schon Einheitsvektoren: n·l genügt."},
        {"ex05.hint.missing_max",
         "You return a negative brightness: light from behind (n·l < 0) would take light away. Return max(0, n·l).",
         "Du gibst eine negative Helligkeit zurück: Licht von hinten (n·l < 0) würde Licht wegnehmen. Gib max(0, n·l) zurück."},
        {"ex05.hint.absolute_value",
         "Light from behind the surface lights it in your solution: |n·l| is positive there. Light from behind gives 0: max(0, n·l).",
         "Bei deiner Lösung beleuchtet Licht von hinter der Fläche diese: |n·l| ist dort positiv. Licht von hinten ergibt 0: max(0, n·l)."},
        {"ex05.hint.wrong_sign",
         "The sign is reversed: surfaces facing the light (n·l > 0) stay dark. l points from the point to the light and n outwards: the brightness is max(0, n·l), not max(0, -n·l).",
         "Das Vorzeichen ist vertauscht: Flächen, die zum Licht schauen (n·l > 0), bleiben dunkel. l zeigt vom Punkt zum Licht und n nach aussen: die Helligkeit ist max(0, n·l), nicht max(0, -n·l)."},
        {"ex05.hint.all_or_nothing",
         "You return 1 for light falling at an angle. The brightness falls off with the angle: it is cos(angle) = n·l.",
         "Du gibst 1 zurück für schräg einfallendes Licht. Die Helligkeit nimmt mit dem Winkel ab: sie ist cos(Winkel) = n·l."},
        {"ex05.hint.angle", "You return the angle itself. The brightness is its cosine, n·l for unit vectors.",
         "Du gibst den Winkel selbst zurück. Die Helligkeit ist sein Kosinus, für Einheitsvektoren n·l."},
        {"ex05.hint.wrong", "For unit vectors l and n the brightness is max(0, n·l).",
         "Für Einheitsvektoren l und n ist die Helligkeit max(0, n·l)."},

        // ---- exercise 7: Plane::intersect ---------------------------------------------------------
        {"ex07.title", "where a ray meets a plane", "wo ein Strahl eine Ebene trifft"},
        {"ex07.implemented", "Plane::intersect is implemented", "Plane::intersect ist programmiert"},
        {"ex07.from_above", "hits from the side n points to", "Treffer von der Seite, in die n zeigt"},
        {"ex07.long_normal", "n need not have length 1", "n muss nicht die Länge 1 haben"},
        {"ex07.from_behind", "rays from the other side", "Strahlen von der anderen Seite"},
        {"ex07.parallel", "rays parallel to the plane", "Strahlen parallel zur Ebene"},
        {"ex07.away", "rays running away from the plane", "Strahlen, die sich von der Ebene entfernen"},
        {"ex07.on_plane", "rays that start on the plane", "Strahlen, die auf der Ebene beginnen"},
        {"ex07.random_hits", "random hits", "zufällige Treffer"},
        {"ex07.random_away", "random rays running away", "zufällige Strahlen, die sich entfernen"},
        {"ex07.random_from_behind", "random rays from the other side", "zufällige Strahlen von der anderen Seite"},
        {"ex07.given", "plane n = {n}, d = {d}; ray v = {v}, w = {w}", "Ebene n = {n}, d = {d}; Strahl v = {v}, w = {w}"},
        {"ex07.hint.not_implemented",
         "Exercise 7 is not implemented yet: replace the line after TODO(ex07) in plane.cpp with your code.",
         "Aufgabe 7 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex07) in plane.cpp durch deinen Code."},
        {"ex07.hint.nan", "You return NaN: probably 0/0 for a ray parallel to the plane (n·w = 0). Test n·w < 0 before you divide.",
         "Du gibst NaN zurück: wohl 0/0 für einen Strahl parallel zur Ebene (n·w = 0). Teste n·w < 0, bevor du teilst."},
        {"ex07.hint.not_positive",
         "You return a t <= 0: that point lies behind the start v of the ray (or is v itself). Only s > 0 counts; otherwise return rt::inf.",
         "Du gibst ein t <= 0 zurück: dieser Punkt liegt hinter dem Startpunkt v des Strahls (oder ist v selbst). Nur s > 0 zählt; sonst gib rt::inf zurück."},
        {"ex07.hint.zero_for_miss", "You return 0 where the ray misses. \"No hit\" is rt::inf: 0 would beat every real hit.",
         "Du gibst 0 zurück, wo der Strahl nichts trifft. «Kein Treffer» ist rt::inf: 0 wäre kleiner als jeder echte Treffer."},
        {"ex07.hint.missed",
         "The ray comes from the side n points to (n·w < 0) and meets the plane, but you report no hit. Check the signs: s = -(d + n·v) / (n·w), and the test n·w < 0.",
         "Der Strahl kommt von der Seite, in die n zeigt (n·w < 0), und trifft die Ebene, aber du meldest keinen Treffer. Prüfe die Vorzeichen: s = -(d + n·v) / (n·w), und den Test n·w < 0."},
        {"ex07.hint.parallel", "A ray parallel to the plane (n·w = 0) never meets it: return rt::inf before dividing by n·w.",
         "Ein Strahl parallel zur Ebene (n·w = 0) trifft sie nie: gib rt::inf zurück, bevor du durch n·w teilst."},
        {"ex07.hint.wrong_side",
         "A plane is seen only from the side n points to: a ray that runs along n (n·w >= 0) or starts on the other side gives rt::inf. Test n·w < 0 and s > 0.",
         "Eine Ebene wird nur von der Seite gesehen, in die n zeigt: ein Strahl, der in Richtung n läuft (n·w >= 0) oder auf der anderen Seite beginnt, ergibt rt::inf. Teste n·w < 0 und s > 0."},
        {"ex07.hint.normalised_n_only",
         "You divided n by its length but not d. The plane n·x + d = 0 is the same for (n, d) and (n/|n|, d/|n|), not for (n/|n|, d). The formula s = -(d + n·v) / (n·w) needs no normalising at all.",
         "Du hast n durch seine Länge geteilt, d aber nicht. Die Ebene n·x + d = 0 ist dieselbe für (n, d) und (n/|n|, d/|n|), nicht für (n/|n|, d). Die Formel s = -(d + n·v) / (n·w) braucht gar kein Normieren."},
        {"ex07.hint.wrong_t",
         "The point v + s w for your s does not satisfy n·x + d = 0. Put the ray into the plane equation: n·v + s n·w + d = 0, so s = -(d + n·v) / (n·w).",
         "Der Punkt v + s w erfüllt für dein s die Gleichung n·x + d = 0 nicht. Setze den Strahl in die Ebenengleichung ein: n·v + s n·w + d = 0, also s = -(d + n·v) / (n·w)."},
        {"ex07.hint.timeout",
         "Plane::intersect needs no loop at all: one formula, s = -(d + n·v) / (n·w), and two tests.",
         "Plane::intersect braucht gar keine Schleife: eine Formel, s = -(d + n·v) / (n·w), und zwei Tests."},

        // ---- exercise 8: Box::get_normal ----------------------------------------------------------
        {"ex08.title", "the outward normal of a box", "die äussere Normale eines Quaders"},
        {"ex08.implemented", "Box::get_normal is implemented", "Box::get_normal ist programmiert"},
        {"ex08.six_faces", "the six faces", "die sechs Seitenflächen"},
        {"ex08.long_box", "a long box", "ein langer Quader"},
        {"ex08.near_edges", "points near edges and corners", "Punkte nahe bei Kanten und Ecken"},
        {"ex08.rounded_points", "points a tiny bit off a face", "Punkte knapp neben einer Fläche"},
        {"ex08.random_points", "random points on random boxes", "zufällige Punkte auf zufälligen Quadern"},
        {"ex08.given", "box lower = {lower}, upper = {upper}; point p = {p}",
         "Quader lower = {lower}, upper = {upper}; Punkt p = {p}"},
        {"ex08.hint.not_implemented",
         "Exercise 8 is not implemented yet: replace the line after TODO(ex08) in box.cpp with your code.",
         "Aufgabe 8 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex08) in box.cpp durch deinen Code."},
        {"ex08.hint.nan", "Your normal contains NaN or an infinite number: the normal of a face is one of (±1, 0, 0), (0, ±1, 0), (0, 0, ±1).",
         "Deine Normale enthält NaN oder eine unendliche Zahl: die Normale einer Fläche ist einer der Vektoren (±1, 0, 0), (0, ±1, 0), (0, 0, ±1)."},
        {"ex08.hint.no_face",
         "You return the zero vector: no face was chosen. Every point of the surface lies on a face; choose the one whose coordinate lies furthest out.",
         "Du gibst den Nullvektor zurück: keine Fläche wurde gewählt. Jeder Punkt der Oberfläche liegt auf einer Fläche; wähle die, deren Koordinate am weitesten aussen liegt."},
        {"ex08.hint.exact_comparison",
         "You return the zero vector for a point a tiny bit off the face. Computed hit points never lie exactly on a face (rounding), so p.x == upper.x fails. Choose the face p is closest to: r = (p - centre) / (upper - lower), and the coordinate with the largest |r_k|.",
         "Du gibst den Nullvektor zurück für einen Punkt knapp neben der Fläche. Berechnete Trefferpunkte liegen wegen Rundung nie genau auf einer Fläche, also schlägt p.x == upper.x fehl. Wähle die Fläche, der p am nächsten ist: r = (p - Mitte) / (upper - lower) und die Koordinate mit dem grössten |r_k|."},
        {"ex08.hint.inward",
         "Your normal points into the box: on the face of the upper corner it is +1 along that axis, on the face of the lower corner -1.",
         "Deine Normale zeigt in den Quader hinein: auf der Fläche der oberen Ecke ist sie +1 in dieser Achse, auf der Fläche der unteren Ecke -1."},
        {"ex08.hint.not_scaled",
         "On this long box you chose the wrong face. Comparing p - centre is not enough when the edges differ in length: divide by the edge lengths, r = (p - centre) / (upper - lower), and take the largest |r_k|.",
         "Bei diesem langen Quader hast du die falsche Fläche gewählt. p - Mitte zu vergleichen genügt nicht, wenn die Kanten verschieden lang sind: teile durch die Kantenlängen, r = (p - Mitte) / (upper - lower), und nimm das grösste |r_k|."},
        {"ex08.hint.not_unit", "Your normal has the right direction but not length 1: it is one of (±1, 0, 0), (0, ±1, 0), (0, 0, ±1).",
         "Deine Normale hat die richtige Richtung, aber nicht die Länge 1: sie ist einer der Vektoren (±1, 0, 0), (0, ±1, 0), (0, 0, ±1)."},
        {"ex08.hint.not_axis", "The normal of a box face is one of (±1, 0, 0), (0, ±1, 0), (0, 0, ±1), not a mixture.",
         "Die Normale einer Quaderfläche ist einer der Vektoren (±1, 0, 0), (0, ±1, 0), (0, 0, ±1), keine Mischung."},
        {"ex08.hint.wrong_face",
         "You chose another face than the one p lies on. With r = (p - centre) / (upper - lower), the face is the axis k with the largest |r_k|, its sign that of r_k.",
         "Du hast eine andere Fläche gewählt als die, auf der p liegt. Mit r = (p - Mitte) / (upper - lower) ist die Fläche die Achse k mit dem grössten |r_k|, ihr Vorzeichen das von r_k."},

        // ---- exercise 9: reflected_direction ------------------------------------------------------
        {"ex09.title", "the direction of the reflected ray", "die Richtung des reflektierten Strahls"},
        {"ex09.implemented", "reflected_direction is implemented", "reflected_direction ist programmiert"},
        {"ex09.straight_back", "light falling straight on goes straight back", "senkrecht einfallendes Licht geht gerade zurück"},
        {"ex09.known_pairs", "known pairs c, c'", "bekannte Paare c, c'"},
        {"ex09.same_length", "c' is as long as c", "c' ist so lang wie c"},
        {"ex09.random_pairs", "random directions and mirrors", "zufällige Richtungen und Spiegel"},
        {"ex09.given", "c = {c}, n = {n}", "c = {c}, n = {n}"},
        {"ex09.unit_length", "|c'| = 1", "|c'| = 1"},
        {"ex09.hint.not_implemented",
         "Exercise 9 is not implemented yet: replace the line after TODO(ex09) in shading.cpp with your code.",
         "Aufgabe 9 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex09) in shading.cpp durch deinen Code."},
        {"ex09.hint.nan", "Your c' contains NaN or an infinite number. c' = 2 (n·c) n - c needs no division.",
         "Dein c' enthält NaN oder eine unendliche Zahl. c' = 2 (n·c) n - c braucht keine Division."},
        {"ex09.hint.sign",
         "Your c' points the opposite way, into the mirror. c and c' share their component along n: c' = 2 (n·c) n - c, not c - 2 (n·c) n.",
         "Dein c' zeigt in die Gegenrichtung, in den Spiegel hinein. c und c' haben dieselbe Komponente in Richtung n: c' = 2 (n·c) n - c, nicht c - 2 (n·c) n."},
        {"ex09.hint.factor_two", "The component along n counts twice: c' = 2 (n·c) n - c. (n·c) n - c only removes it.",
         "Die Komponente in Richtung n zählt doppelt: c' = 2 (n·c) n - c. (n·c) n - c entfernt sie nur."},
        {"ex09.hint.swapped", "c and n have swapped their roles: c' = 2 (n·c) n - c.",
         "c und n haben ihre Rollen vertauscht: c' = 2 (n·c) n - c."},
        {"ex09.hint.unchanged", "You return c itself: the mirror turns it, c' = 2 (n·c) n - c.",
         "Du gibst c selbst zurück: der Spiegel dreht es, c' = 2 (n·c) n - c."},
        {"ex09.hint.length", "c' must be as long as c (a mirror changes only the direction): c' = 2 (n·c) n - c.",
         "c' muss so lang sein wie c (ein Spiegel ändert nur die Richtung): c' = 2 (n·c) n - c."},
        {"ex09.hint.wrong", "The mirror image of c at the normal n is c' = 2 (n·c) n - c.",
         "Das Spiegelbild von c an der Normalen n ist c' = 2 (n·c) n - c."},

        // ---- exercise 10: reflection_shader -------------------------------------------------------
        {"ex10.title", "the colour a mirror shows (recursive)", "die Farbe, die ein Spiegel zeigt (rekursiv)"},
        {"ex10.implemented", "reflection_shader is implemented", "reflection_shader ist programmiert"},
        {"ex10.mirror_shows_wall", "a mirror shows the red box in front of it", "ein Spiegel zeigt den roten Quader vor ihm"},
        {"ex10.miss_is_black", "a reflected ray that meets nothing gives black", "ein reflektierter Strahl, der nichts trifft, ergibt Schwarz"},
        {"ex10.depth_passed_on", "the depth is passed on unchanged", "die Tiefe wird unverändert weitergegeben"},
        {"ex10.given", "c = {c}, n = {n}, p = {p}, depth {depth}; {scene}", "c = {c}, n = {n}, p = {p}, Tiefe {depth}; {scene}"},
        {"ex10.wall_scene", "a mirror floor z = 0, a red box where c' points and a green one where c points",
         "ein Spiegelboden z = 0, ein roter Quader, wohin c' zeigt, und ein grüner, wohin c zeigt"},
        {"ex10.mirror_scene", "two half mirrors z = 0 and z = 1 facing each other (ambient 0.5, reflection 0.5)",
         "zwei halbe Spiegel z = 0 und z = 1, einander gegenüber (ambient 0.5, reflection 0.5)"},
        {"ex10.hint.not_implemented",
         "Exercise 10 is not implemented yet: replace the line after TODO(ex10) in shading.cpp with your code.",
         "Aufgabe 10 ist noch nicht programmiert: ersetze die Zeile nach TODO(ex10) in shading.cpp durch deinen Code."},
        {"ex10.hint.nan",
         "Your colour contains NaN or an infinite number. A colour is three finite numbers; where the reflected ray meets nothing it is black, {0.0, 0.0, 0.0}.",
         "Deine Farbe enthält NaN oder eine unendliche Zahl. Eine Farbe besteht aus drei endlichen Zahlen; wo der reflektierte Strahl nichts trifft, ist sie schwarz, {0.0, 0.0, 0.0}."},
        {"ex10.hint.wrong_colour",
         "This is not the colour of what the reflected ray meets. Follow c' = reflected_direction(c, n) from p with nearest_obstacle(scene, p, c_prime) and return hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth).",
         "Das ist nicht die Farbe dessen, was der reflektierte Strahl trifft. Verfolge c' = reflected_direction(c, n) ab p mit nearest_obstacle(scene, p, c_prime) und gib hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth) zurück."},
        {"ex10.hint.used_c",
         "You followed c, not the reflected direction: the mirror shows what lies along c' = reflected_direction(c, n).",
         "Du bist c gefolgt, nicht der reflektierten Richtung: der Spiegel zeigt, was in Richtung c' = reflected_direction(c, n) liegt."},
        {"ex10.hint.lost",
         "The reflected ray meets an object, but you return black. Follow c' from p with nearest_obstacle and return the shader of the object it hits.",
         "Der reflektierte Strahl trifft ein Objekt, aber du gibst Schwarz zurück. Verfolge c' ab p mit nearest_obstacle und gib den Shader des getroffenen Objekts zurück."},
        {"ex10.hint.miss_not_black", "When the reflected ray meets nothing (!hit), the mirror shows black: {0.0, 0.0, 0.0}.",
         "Trifft der reflektierte Strahl nichts (!hit), zeigt der Spiegel Schwarz: {0.0, 0.0, 0.0}."},
        {"ex10.hint.depth_decreased",
         "You made depth smaller, but the shader already does that before it calls reflection_shader: pass depth on unchanged. (With depth - 1 the mirrors show one reflection too few.)",
         "Du hast depth verkleinert, aber das macht der Shader schon, bevor er reflection_shader aufruft: gib depth unverändert weiter. (Mit depth - 1 zeigen die Spiegel eine Spiegelung zu wenig.)"},
        {"ex10.hint.depth_ignored",
         "The number of reflections does not follow depth: pass depth on unchanged to hit.object->shader(..., depth).",
         "Die Zahl der Spiegelungen folgt nicht depth: gib depth unverändert an hit.object->shader(..., depth) weiter."},
        {"ex10.hint.crash",
         "Two mirrors face each other here: if depth does not get smaller from one reflection to the next, the recursion never ends and the program runs out of stack. Pass depth on unchanged (the shader makes it smaller).",
         "Hier stehen sich zwei Spiegel gegenüber: wird depth von einer Spiegelung zur nächsten nicht kleiner, endet die Rekursion nie, und dem Programm geht der Stapelspeicher aus. Gib depth unverändert weiter (der Shader verkleinert es)."},

        // ---- how a child process ended ----------------------------------------------------------------
        {"signal.SIGSEGV", "segmentation fault: the code used memory it does not own, or the stack overflowed",
         "Speicherzugriffsfehler: der Code hat Speicher benutzt, der ihm nicht gehört, oder der Stapel ist übergelaufen"},
        {"signal.SIGBUS", "bus error: a memory access that cannot be done", "Busfehler: ein Speicherzugriff, der nicht möglich ist"},
        {"signal.SIGFPE", "arithmetic error, such as a whole-number division by zero", "Rechenfehler, etwa eine ganzzahlige Division durch null"},
        {"signal.SIGILL", "illegal instruction (often: a function that must return a value reached its end without return)",
         "ungültiger Befehl (oft: eine Funktion, die einen Wert zurückgeben muss, kam ohne return an ihr Ende)"},
        {"signal.SIGABRT", "abort: a failed assert, or an exception nothing caught", "Abbruch: ein fehlgeschlagenes assert oder eine nicht abgefangene Ausnahme"},
        {"signal.SIGKILL", "killed (perhaps for using too much memory)", "abgeschossen (vielleicht wegen zu viel Speicher)"},
        {"signal.SIGTERM", "terminated from outside", "von aussen beendet"},
        {"signal.SIGXCPU", "too much processor time", "zu viel Rechenzeit"},
        {"signal.SIGTRAP", "trap: a check the compiler built in failed", "Trap: eine eingebaute Prüfung des Compilers schlug fehl"},
        {"signal.STATUS_ACCESS_VIOLATION", "access violation: the code used memory it does not own",
         "Zugriffsverletzung: der Code hat Speicher benutzt, der ihm nicht gehört"},
        {"signal.STATUS_STACK_OVERFLOW", "stack overflow: a recursion that never ends?", "Stapelüberlauf: eine Rekursion, die nie endet?"},
        {"signal.STATUS_INTEGER_DIVIDE_BY_ZERO", "whole-number division by zero", "ganzzahlige Division durch null"},
        {"signal.STATUS_ILLEGAL_INSTRUCTION", "illegal instruction", "ungültiger Befehl"},
        {"signal.STATUS_STACK_BUFFER_OVERRUN", "the program stopped itself (an exception nothing caught, or abort)",
         "das Programm hat sich selbst beendet (eine nicht abgefangene Ausnahme oder abort)"},
        {"signal.STATUS_NO_MEMORY", "out of memory", "kein Speicher mehr"},
        {"signal.other", "an unexpected end", "ein unerwartetes Ende"},

        // ---- the report -------------------------------------------------------------------------------
        {"ui.hint", "Hint: {hint}", "Tipp: {hint}"},
        {"ui.printed", "Your program printed:\n{output}", "Dein Programm hat ausgegeben:\n{output}"},
        {"ui.crashed", "the program crashed: {signal}, {description}", "das Programm ist abgestürzt: {signal}, {description}"},
        {"ui.out_of_memory", "your code ran out of memory (the limit is {limit} MB)", "deinem Code ging der Speicher aus (die Grenze ist {limit} MB)"},
        {"ui.exception", "your code threw an exception: {what}", "dein Code hat eine Ausnahme geworfen: {what}"},
        {"ui.timed_out", "stopped after {seconds} s: the code did not finish", "nach {seconds} s abgebrochen: der Code wurde nicht fertig"},
        {"ui.exited", "the program ended in the middle of the check (exit code {code})",
         "das Programm hat mitten in der Prüfung aufgehört (Exit-Code {code})"},
        {"ui.not_run", "not run: the checks before it took too long", "nicht ausgeführt: die Prüfungen davor brauchten zu lange"},
        {"ui.rendering", "rendering {scene}", "beim Rendern von {scene}"},
        {"ui.silhouette.sphere.one", "your sphere covers {yours} pixels, the reference {reference}",
         "deine Kugel bedeckt {yours} Pixel, die der Referenz {reference}"},
        {"ui.silhouette.sphere.many", "your spheres cover {yours} pixels, the reference {reference}",
         "deine Kugeln bedecken {yours} Pixel, die der Referenz {reference}"},
        {"ui.silhouette.plane.one", "your plane covers {yours} pixels, the reference {reference}",
         "deine Ebene bedeckt {yours} Pixel, die der Referenz {reference}"},
        {"ui.silhouette.plane.many", "your planes cover {yours} pixels, the reference {reference}",
         "deine Ebenen bedecken {yours} Pixel, die der Referenz {reference}"},
        {"ui.silhouette.box.one", "your box covers {yours} pixels, the reference {reference}",
         "dein Quader bedeckt {yours} Pixel, der der Referenz {reference}"},
        {"ui.silhouette.box.many", "your boxes cover {yours} pixels, the reference {reference}",
         "deine Quader bedecken {yours} Pixel, die der Referenz {reference}"},
        {"ui.silhouette_heading", "The silhouettes differ:", "Die Umrisse sind verschieden:"},
        {"ui.nan_pixels", "{count} pixels have a NaN colour (magenta in your picture).", "{count} Pixel haben eine NaN-Farbe (magenta in deinem Bild)."},
        {"ui.infinite_pixels", "{count} pixels have an infinite colour.", "{count} Pixel haben eine unendliche Farbe."},
        {"ui.first_bad_pixel", "The first one is in row {row}, column {column}.", "Das erste liegt in Zeile {row}, Spalte {column}."},
        {"ui.pictures", "Pictures: {path} (yours | reference | difference)", "Bilder: {path} (deines | Referenz | Unterschied)"},
        {"ui.image_numbers",
         "{count} pixels ({percent} %) differ from the reference by more than {levels} levels (allowed: {allowed}); the largest difference is {largest} of 255.",
         "{count} Pixel ({percent} %) weichen um mehr als {levels} Stufen von der Referenz ab (erlaubt: {allowed}); die grösste Abweichung ist {largest} von 255."},
        {"ui.and", " and ", " und "},
        {"ui.needs_one", "needs exercise {list} first", "braucht zuerst Aufgabe {list}"},
        {"ui.needs_many", "needs exercises {list} first", "braucht zuerst die Aufgaben {list}"},
        {"ui.image_title", "picture {scene}", "Bild {scene}"},
        {"ui.image_own_crash", "not rendered: first fix the crash or the endless loop in the checks above",
         "nicht gerendert: behebe zuerst den Absturz oder die Endlosschleife in den Prüfungen oben"},
        {"ui.as_above", "(as above)", "(wie oben)"},
        {"ui.output_unwritable", "cannot write the pictures into the folder '{path}'", "kann die Bilder nicht in den Ordner «{path}» schreiben"},
        {"ui.verdict.passed", "passed", "bestanden"},
        {"ui.verdict.not_implemented", "not implemented yet", "noch nicht programmiert"},
        {"ui.verdict.crashed", "CRASHED", "ABGESTÜRZT"},
        {"ui.verdict.timed_out", "TIMED OUT", "ZEIT ÜBERSCHRITTEN"},
        {"ui.verdict.failed", "FAILED", "NICHT BESTANDEN"},
        {"ui.verdict.waits", "waits for exercise {list}", "wartet auf Aufgabe {list}"},
        {"ui.column.exercise", "exercise", "Aufgabe"},
        {"ui.column.units", "checks", "Prüfungen"},
        {"ui.column.images", "images", "Bilder"},
        {"ui.column.verdict", "result", "Ergebnis"},
        {"ui.outcome.passed", "passed", "bestanden"},
        {"ui.outcome.failed", "failed", "nicht bestanden"},
        {"ui.outcome.blocked", "waiting", "wartet"},
        {"ui.outcome.crashed", "crashed", "abgestürzt"},
        {"ui.outcome.timed_out", "timed out", "Zeit überschritten"},
        {"ui.outcome.not_run", "not run", "nicht ausgeführt"},
        {"ui.exercise_heading", "Exercise {number}: {function} ({file})", "Aufgabe {number}: {function} ({file})"},
        {"ui.more_failures", "... and {count} more (grader {number} --verbose shows them all)",
         "... und {count} weitere (grader {number} --verbose zeigt alle)"},
        {"ui.warning", "warning: {text}", "Warnung: {text}"},
        {"ui.pictures_folder", "Your pictures, the references and the differences are in {path}/",
         "Deine Bilder, die Referenzen und die Unterschiede liegen in {path}/"},
        {"ui.summary.all_passed", "Every exercise checked here passes.", "Alle hier geprüften Aufgaben sind bestanden."},
        {"ui.summary.not_all", "Not everything passes yet: start with the first exercise in the table that does not.",
         "Noch ist nicht alles bestanden: beginne mit der ersten Aufgabe in der Tabelle, die nicht bestanden ist."},
        {"ui.test_name", "Exercise {number}: {title}", "Aufgabe {number}: {title}"},
        {"ui.error", "grader: error: {text}", "grader: Fehler: {text}"},
        {"ui.see_help", "grader --help shows the options.", "grader --help zeigt die Optionen."},
        {"ui.list_heading", "The code exercises (grader N checks exercise N):", "Die Programmieraufgaben (grader N prüft Aufgabe N):"},
        {"ui.list_images", "pictures compared: {scenes}", "verglichene Bilder: {scenes}"},
        {"ui.list_theory", "Exercises {list} are theory: they are answered on the sheets.",
         "Die Aufgaben {list} sind Theorie: sie werden auf den Blättern gelöst."},
        {"ui.error.bad_seconds", "{option} expects a number of seconds above 0 (at most 3600), got '{value}'",
         "{option} erwartet eine Anzahl Sekunden über 0 (höchstens 3600), erhalten «{value}»"},
        {"ui.error.bad_count", "{option} expects a whole number from 0 to {high}, got '{value}'",
         "{option} erwartet eine ganze Zahl von 0 bis {high}, erhalten «{value}»"},
        {"ui.error.needs_value", "{option} needs a value", "{option} braucht einen Wert"},
        {"ui.error.theory",
         "exercise {number} is a theory exercise, answered on the sheet: there is no code to check. The code exercises are 2, 4, 5, 7, 8, 9 and 10.",
         "Aufgabe {number} ist eine Theorieaufgabe und wird auf dem Blatt gelöst: es gibt keinen Code zu prüfen. Die Programmieraufgaben sind 2, 4, 5, 7, 8, 9 und 10."},
        {"ui.error.unknown_exercise", "'{text}' is not an exercise: the code exercises are 2, 4, 5, 7, 8, 9 and 10 (also written ex02, ex04, ...)",
         "«{text}» ist keine Aufgabe: die Programmieraufgaben sind 2, 4, 5, 7, 8, 9 und 10 (auch ex02, ex04, ... geschrieben)"},
        {"ui.error.bad_language", "--lang expects en or de, got '{value}'", "--lang erwartet en oder de, erhalten «{value}»"},
        {"ui.error.unknown_option", "unknown option '{option}'", "unbekannte Option «{option}»"},
        {"ui.usage",
         "usage: grader [EXERCISE ...] [options]\n"
         "\n"
         "Checks your solutions of the code exercises 2, 4, 5, 7, 8, 9 and 10: each function\n"
         "on its own, and the pictures it renders compared with the reference images.\n"
         "  grader            checks every exercise\n"
         "  grader 2          checks exercise 2 (also: grader ex02)\n"
         "  grader 2 5 7      checks exercises 2, 5 and 7\n"
         "\n"
         "options:\n"
         "  --list             list the exercises and the pictures compared for each\n"
         "  -v, --verbose      show every check, also those that pass\n"
         "  -o, --output DIR   folder for the pictures (default: grader-output)\n"
         "  --json FILE        write the results for Gradescope (results.json)\n"
         "  --junit FILE       write the results as JUnit XML (CI, GitHub Classroom)\n"
         "  --lang en|de       language of the messages (default: from LANG)\n"
         "  --timeout S        stop your code after S seconds per exercise and picture (default 5)\n"
         "  --memory MB        memory your code may use (default 2048; 0 = no limit)\n"
         "  --seed N           seed of the random checks (default 1)\n"
         "  --references DIR   folder of the reference images\n"
         "  -h, --help         show this help\n"
         "\n"
         "Exit status: 0 if every exercise checked passes, 1 if not, 2 for a wrong command\n"
         "line or unusable reference images.\n",
         "Aufruf: grader [AUFGABE ...] [Optionen]\n"
         "\n"
         "Prüft deine Lösungen der Programmieraufgaben 2, 4, 5, 7, 8, 9 und 10: jede Funktion\n"
         "für sich und die Bilder, die sie rendert, im Vergleich mit den Referenzbildern.\n"
         "  grader            prüft alle Aufgaben\n"
         "  grader 2          prüft Aufgabe 2 (auch: grader ex02)\n"
         "  grader 2 5 7      prüft die Aufgaben 2, 5 und 7\n"
         "\n"
         "Optionen:\n"
         "  --list             zeigt die Aufgaben und die Bilder, die zu jeder verglichen werden\n"
         "  -v, --verbose      zeigt jede Prüfung, auch die bestandenen\n"
         "  -o, --output DIR   Ordner für die Bilder (Standard: grader-output)\n"
         "  --json DATEI       schreibt die Ergebnisse für Gradescope (results.json)\n"
         "  --junit DATEI      schreibt die Ergebnisse als JUnit-XML (CI, GitHub Classroom)\n"
         "  --lang en|de       Sprache der Meldungen (Standard: aus LANG)\n"
         "  --timeout S        bricht deinen Code nach S Sekunden pro Aufgabe und Bild ab (Standard 5)\n"
         "  --memory MB        Speicher, den dein Code brauchen darf (Standard 2048; 0 = keine Grenze)\n"
         "  --seed N           Startwert der Zufallsprüfungen (Standard 1)\n"
         "  --references DIR   Ordner der Referenzbilder\n"
         "  -h, --help         zeigt diese Hilfe\n"
         "\n"
         "Exit-Status: 0, wenn jede geprüfte Aufgabe bestanden ist, 1 sonst, 2 bei einer falschen\n"
         "Befehlszeile oder unbrauchbaren Referenzbildern.\n"},
        {"ui.usage_teacher",
         "usage: grader-reference [EXERCISE ...] [options]\n"
         "       grader-reference --regenerate [--references DIR]\n"
         "\n"
         "The grader built with the teacher's code (reference/): every exercise passes.\n"
         "  --regenerate       render every graded scene with the reference code into\n"
         "                     grader/references/ (or DIR) and write manifest.txt; the old\n"
         "                     images stay until all new ones are complete\n"
         "All other options are those of grader (grader --help).\n",
         "Aufruf: grader-reference [AUFGABE ...] [Optionen]\n"
         "        grader-reference --regenerate [--references DIR]\n"
         "\n"
         "Der Grader mit dem Code der Lehrperson (reference/): jede Aufgabe ist bestanden.\n"
         "  --regenerate       rendert jede geprüfte Szene mit dem Referenzcode nach\n"
         "                     grader/references/ (oder DIR) und schreibt manifest.txt; die alten\n"
         "                     Bilder bleiben, bis alle neuen fertig sind\n"
         "Alle anderen Optionen sind die von grader (grader --help).\n"},

        // ---- the reference images ---------------------------------------------------------------------
        {"ref.what_to_do",
         "The reference images belong to the course: restore them (git checkout -- grader/references) or ask your teacher. A teacher makes them anew with: build/bin/grader-reference --regenerate",
         "Die Referenzbilder gehören zum Kurs: stelle sie wieder her (git checkout -- grader/references) oder frage deine Lehrperson. Eine Lehrperson erstellt sie neu mit: build/bin/grader-reference --regenerate"},
        {"ref.manifest_missing", "the list of reference images {path} is missing", "die Liste der Referenzbilder {path} fehlt"},
        {"ref.manifest_bad_line", "{path}, line {line}: the grader does not understand this line (the file is damaged or was edited by hand)",
         "{path}, Zeile {line}: der Grader versteht diese Zeile nicht (die Datei ist beschädigt oder wurde von Hand geändert)"},
        {"ref.not_in_manifest", "{path} has no entry for the scene {scene}", "{path} hat keinen Eintrag für die Szene {scene}"},
        {"ref.missing", "the reference image {path} is missing", "das Referenzbild {path} fehlt"},
        {"ref.unreadable", "the reference image cannot be read: {reason}", "das Referenzbild ist nicht lesbar: {reason}"},
        {"ref.wrong_size", "the reference image {path} has {size} pixels; the grader compares pictures of {expected} pixels",
         "das Referenzbild {path} hat {size} Pixel; der Grader vergleicht Bilder mit {expected} Pixeln"},
        {"ref.not_manifest",
         "the reference image {path} is not the file listed in manifest.txt (its SHA-256 differs): it was changed or damaged",
         "das Referenzbild {path} ist nicht die Datei aus manifest.txt (ihr SHA-256 ist anders): sie wurde verändert oder beschädigt"},
        {"ref.tolerance_changed",
         "the reference images were made for the tolerance '{made}', the grader now uses '{now}'; a teacher should run grader-reference --regenerate",
         "die Referenzbilder wurden für die Toleranz «{made}» gemacht, der Grader braucht jetzt «{now}»; eine Lehrperson sollte grader-reference --regenerate ausführen"},
        {"ref.definition_changed",
         "the scene {scene} has changed since its reference image was made, so its picture may differ for that reason alone; a teacher should run grader-reference --regenerate",
         "die Szene {scene} wurde geändert, seit ihr Referenzbild gemacht wurde; ihr Bild kann schon deshalb abweichen. Eine Lehrperson sollte grader-reference --regenerate ausführen"},

        // ---- the teacher's command ----------------------------------------------------------------------
        {"teacher.bad_colours", "the reference code gives NaN or infinite colours in {scene}: no reference image written",
         "der Referenzcode ergibt NaN oder unendliche Farben in {scene}: kein Referenzbild geschrieben"},
        {"teacher.new", "{path}: new ({size})", "{path}: neu ({size})"},
        {"teacher.same", "{path}: unchanged ({size})", "{path}: unverändert ({size})"},
        {"teacher.changed", "{path}: changed ({size})", "{path}: geändert ({size})"},
        {"teacher.done", "wrote {path} (tolerance {tolerance})", "{path} geschrieben (Toleranz {tolerance})"},
    };
    return entries;
}

}  // namespace rt::grader
