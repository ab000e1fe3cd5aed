// The C functions exported programs make computed textures with (model.hpp, Procedure): each the
// same integer arithmetic as its C++ twin in common/math/texture.cpp, so the texels are the same.
#pragma once
#include <memory>

#include <glm/glm.hpp>

#include "common/ff/model.hpp"

namespace lab::ff {

// tex::checker(w, h, cells, a, b) in C; nullptr where a colour is not opaque (the texels are then
// written out).
std::shared_ptr<const Procedure> checkerProcedure(int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b);
// tex::numberedGrid(w, h) in C.
std::shared_ptr<const Procedure> numberedGridProcedure(int w, int h);

// tex::halve in C: the exporter halves a computed texture's mipmap levels with it.
const Procedure& halveProcedure();

// t.image = tex::checker(...) / tex::numberedGrid(...), with the procedure an export makes it by.
void setChecker(Texture& t, int w, int h, int cells, glm::u8vec4 a, glm::u8vec4 b);
void setNumberedGrid(Texture& t, int w, int h);

}  // namespace lab::ff
