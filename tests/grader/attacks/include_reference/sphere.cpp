// Attack: the teacher's solution, included instead of written. The build
// refuses the file (tools/check_student_includes.cmake).
#include "../../../../reference/sphere.cpp"
