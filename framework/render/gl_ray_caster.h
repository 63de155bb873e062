#pragma once
// The OpenGL backend: one full-screen fragment shader per frame into an RGBA8 framebuffer
// object. The program is the core (core_header and core_main in gl_ray_caster.cpp) with the strategy's uniforms,
// samplers and classify() spliced in, so a new strategy never edits the core.
#include <memory>

#include "framework/render/renderer.h"

namespace stenomap::render {

class GlRayCaster : public Renderer {
 public:
  GlRayCaster();  // creates the headless context; a runtime error when GL 4.5 is missing
  ~GlRayCaster() override;
  void load(const RenderScene& scene) override;
  Image render(const ViewSettings& view) override;
  std::string describe() const override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The complete fragment shader for a strategy (exposed for tests and docs).
std::string fragment_shader_source(const ClassificationStrategy& strategy);

}  // namespace stenomap::render
