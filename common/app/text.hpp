// Scene labels, drawn on the CPU into the read-back image with Dear ImGui's built-in pixel font
// (ProggyClean, 13 px). The same code serves the modern render, the legacy twin, headless runs
// and window screenshots, so labels never make two renders of one scene differ.
#pragma once
#include <vector>

#include "common/image/image.hpp"
#include "common/app/scene.hpp"

namespace lab {

// Returns each label's box: the pixels it changed lie inside (a student program draws no labels:
// the grader leaves these boxes out, from the screenshot's "lab:labels").
std::vector<Box> drawLabels(Image& img, const std::vector<Label>& labels);
float labelWidth(const std::string& text);  // pixels
constexpr float kLabelHeight = 13.0f;

}  // namespace lab
