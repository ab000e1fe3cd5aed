#include "common/ff/scene.hpp"

#include "common/ff/legacy.hpp"
#include "common/ff/print.hpp"

namespace lab {

void ModelScene::draw(Frame& f) {
  const ff::FrameDesc d = describe(f);
  renderer_->draw(d, f.width, f.height);
}

void ModelScene::drawLegacy(Frame& f) {
  const ff::FrameDesc d = describe(f);
  ff::drawLegacy(d, f.width, f.height);
}

std::string ModelScene::printGl(Frame& f) const { return ff::printGl(describe(f), f.width, f.height); }

std::string ModelScene::exportGlut(Frame& f, const std::string& title, const std::string& header) const {
  ff::ExportOptions o;
  o.title = title;
  o.header = header;
  return ff::exportGlut(describe(f), f.width, f.height, o);
}

}  // namespace lab
