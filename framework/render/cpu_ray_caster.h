#pragma once
// The CPU reference ray caster: the equations of renderer.h in C++, one TBB task per
// image row. Slow but exact; the GL backend is tested against it.
#include "framework/render/renderer.h"

namespace stenomap::render {

class CpuRayCaster : public Renderer {
 public:
  void load(const RenderScene& scene) override;
  Image render(const ViewSettings& view) override;
  std::string describe() const override;

 private:
  RenderScene scene_;
  TransferFunctionTable table_;
  std::vector<AuxiliaryVolume> volumes_;
};

}  // namespace stenomap::render
