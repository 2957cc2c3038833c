// A render worker's answer: the pixels and what the grader tells the
// student about them (CheckedRender), or the exception the student's code
// threw. Encoded by the worker, decoded and checked by the judge.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "grader/images/render_check.h"

namespace rt::grader::wire {

std::string encode_render(const CheckedRender& render);
std::string encode_render_exception(std::string_view what);

struct RenderAnswer {
    std::optional<CheckedRender> render;  // empty: the student's code threw `exception`
    std::string exception;
};
// Throws WireError unless the bytes are one well-formed answer whose image
// has exactly width x height pixels and whose counts add up.
RenderAnswer decode_render(std::string_view bytes, int width, int height);

}  // namespace rt::grader::wire
