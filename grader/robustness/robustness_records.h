// One stress case's figures as a record ("case NAME key=value ..."): how
// the worker that ran it (grader --robustness) sends it to the judge.
#pragma once

#include "grader/robustness/stress/stress.h"
#include "grader/children/protocol.h"

namespace rt::grader {

Record encode_case(const stress::CaseResult& c);
// Unknown keys are ignored; a missing count reads as -1 (not measured).
stress::CaseResult decode_case(const Record& r);

}  // namespace rt::grader
