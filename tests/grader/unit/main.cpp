// The grader's own unit tests. The grader's check suites (ex02, ...) are
// linked in too; they are left out here, because the grader runs them (see
// the "reference" tests).
#include <doctest/doctest.h>

int main(int argc, char** argv) {
    doctest::Context context;
    context.setOption("test-suite-exclude", "ex*");
    context.applyCommandLine(argc, argv);
    return context.run();
}
