// The entry point of `grader` and `grader-reference` (RT_GRADER_TEACHER=1).
#include "grader/program.h"

#ifndef RT_GRADER_TEACHER
#define RT_GRADER_TEACHER 0
#endif

int main(int argc, char** argv) { return rt::grader::run_program(argc, argv, RT_GRADER_TEACHER != 0); }
