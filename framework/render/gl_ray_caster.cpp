#include "framework/render/gl_ray_caster.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "framework/render/egl_context.h"
#include "framework/render/gl_compute.h"
#include "framework/util/error.h"

namespace stenomap::render {
namespace {

// The GLSL half of renderer.h; keep it in step with cpu_ray_caster.cpp.
const char* const vertex_shader = R"(#version 450 core
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* const core_header = R"(#version 450 core
uniform sampler3D u_intensity;
uniform sampler1D u_tf;
uniform vec2 u_tf_range;       // lo, hi
uniform float u_tf_size;
uniform vec3 u_eye, u_forward, u_right, u_up;
uniform float u_half_height, u_aspect;
uniform bool u_perspective;
uniform vec2 u_resolution;
uniform vec3 u_extent, u_box_lo, u_box_hi, u_size, u_spacing;
uniform float u_step, u_alpha_exponent, u_termination;
uniform bool u_shading;
uniform vec4 u_phong;          // ambient, diffuse, specular, shininess
uniform vec3 u_background;
out vec4 frag_color;

// TF_c, TF_alpha (eq. 3.11) from the baked table, texel centres as in TransferFunctionTable.
vec4 tf1d(float intensity) {
  float u = clamp((intensity - u_tf_range.x) / (u_tf_range.y - u_tf_range.x), 0.0, 1.0);
  return texture(u_tf, (u * (u_tf_size - 1.0) + 0.5) / u_tf_size);
}
)";

const char* const core_main = R"(
float intensity_at(vec3 pos) { return texture(u_intensity, pos).r; }

vec4 shade(vec4 c, vec3 pos, vec3 dir) {
  if (!u_shading) return c;
  vec3 grad;
  for (int a = 0; a < 3; ++a) {
    vec3 lo = pos, hi = pos;
    float d = 1.0 / u_size[a];
    lo[a] -= d;
    hi[a] += d;
    grad[a] = (intensity_at(hi) - intensity_at(lo)) / (2.0 * u_spacing[a]);
  }
  float len = length(grad);
  if (len < 1e-3) return c;
  float ndl = abs(dot(grad, dir) / len);
  float lit = u_phong.x + u_phong.y * ndl, spec = u_phong.z * pow(ndl, u_phong.w);
  return vec4(c.rgb * lit + spec, c.a);
}

bool intersect_box(vec3 o, vec3 d, out float t0, out float t1) {
  t0 = 0.0;
  t1 = 1e30;
  for (int a = 0; a < 3; ++a) {
    float inv = 1.0 / (abs(d[a]) < 1e-8 ? 1e-8 : d[a]);
    float ta = (u_box_lo[a] - o[a]) * inv, tb = (u_box_hi[a] - o[a]) * inv;
    if (ta > tb) { float s = ta; ta = tb; tb = s; }
    t0 = max(t0, ta);
    t1 = min(t1, tb);
  }
  return t1 > t0;
}

void main() {
  // gl_FragCoord.y counts from the bottom; rows are flipped on read-back.
  float u = (gl_FragCoord.x / u_resolution.x * 2.0 - 1.0) * u_aspect;
  float v = gl_FragCoord.y / u_resolution.y * 2.0 - 1.0;
  vec3 o, d;
  if (u_perspective) {
    o = u_eye;
    d = normalize(u_forward + (u * u_right + v * u_up) * u_half_height);
  } else {
    o = u_eye + (u * u_right + v * u_up) * u_half_height;
    d = u_forward;
  }
  vec3 color = vec3(0.0);
  float a = 0.0, t0, t1;
  if (intersect_box(o, d, t0, t1)) {
    for (float t = t0 + 0.5 * u_step; t < t1 && a < u_termination; t += u_step) {
      vec3 pos = (o + t * d) / u_extent;
      vec4 c = classify(intensity_at(pos), pos);
      if (c.a <= 0.0) continue;
      c = shade(c, pos, d);
      float alpha = 1.0 - pow(1.0 - min(c.a, 1.0), u_alpha_exponent);
      float w = (1.0 - a) * alpha;
      color += w * c.rgb;
      a += w;
    }
  }
  frag_color = vec4(color + (1.0 - a) * u_background, 1.0);
}
)";

const char* glsl_type(size_t components) {
  static const char* const types[] = {"float", "vec2", "vec3", "vec4"};
  if (components < 1 || components > 4) throw runtime_error("strategy uniform", "expected 1 to 4 components");
  return types[components - 1];
}

GLuint texture_3d(GLenum internal_format, GLenum type, const void* data, const Geometry& g, bool linear) {
  GLuint t;
  glCreateTextures(GL_TEXTURE_3D, 1, &t);
  glTextureStorage3D(t, 1, internal_format, GLsizei(g.size[0]), GLsizei(g.size[1]), GLsizei(g.size[2]));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage3D(t, 0, 0, 0, 0, GLsizei(g.size[0]), GLsizei(g.size[1]), GLsizei(g.size[2]), GL_RED, type, data);
  GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, filter);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(t, wrap, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

std::string fragment_shader_source(const ClassificationStrategy& strategy) {
  std::string s = core_header;
  for (const auto& v : strategy.volumes()) s += fmt::format("uniform sampler3D {};\n", v.sampler);
  for (const auto& u : strategy.uniforms()) s += fmt::format("uniform {} {};\n", glsl_type(u.value.size()), u.name);
  s += "\n// ---- classification strategy ----\n" + strategy.glsl() + "\n// ---- core ----\n";
  return s + core_main;
}

struct GlRayCaster::State {
  EglContext context;
  GLuint program = 0, vao = 0, tf = 0;
  std::vector<GLuint> textures;  // intensity, then the strategy's volumes
  RenderScene scene;
  TransferFunctionTable table;
  // The intensity texture outlives a scene that renders the same voxels (an interactive
  // viewer reloads the scene for every change of TF or parameter).
  // The handle keeps the voxels alive, so their address cannot be reused by another volume.
  GLuint intensity = 0;
  Volume<float> intensity_volume;

  std::string program_source;  // the program outlives scenes with the same shader
  bool loaded = false;         // the last load() completed

  void release_scene() {
    if (textures.size() > 1) glDeleteTextures(GLsizei(textures.size() - 1), textures.data() + 1);
    if (tf) glDeleteTextures(1, &tf);
    tf = 0;
    textures.clear();
  }
  void release_program() {
    if (program) glDeleteProgram(program);
    program = 0;
    program_source.clear();
  }
  void release_intensity() {
    if (intensity) glDeleteTextures(1, &intensity);
    intensity = 0;
    intensity_volume = {};
  }
  GLint at(const char* name) const { return glGetUniformLocation(program, name); }
};

GlRayCaster::GlRayCaster() : state_(std::make_unique<State>()) { glCreateVertexArrays(1, &state_->vao); }

GlRayCaster::~GlRayCaster() {
  try {
    state_->context.make_current();
  } catch (const Error&) {
    return;  // the context goes with its objects
  }
  state_->release_scene();
  state_->release_program();
  state_->release_intensity();
  glDeleteVertexArrays(1, &state_->vao);
}

void GlRayCaster::load(const RenderScene& scene) {
  check_scene(scene);
  State& s = *state_;
  s.context.make_current();
  s.loaded = false;
  s.release_scene();
  s.scene = scene;
  s.table = TransferFunctionTable::bake(scene.tf);

  const std::string source = fragment_shader_source(*scene.strategy);
  if (!s.program || source != s.program_source) {  // a new parameter value keeps the program
    if (s.program) glDeleteProgram(s.program);
    s.program = 0;
    s.program_source.clear();
    GLuint vs = compile_shader(GL_VERTEX_SHADER, vertex_shader), fs = compile_shader(GL_FRAGMENT_SHADER, source);
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      glDeleteProgram(program);
      throw runtime_error("OpenGL shader", "the ray-casting program did not link");
    }
    s.program = program;
    s.program_source = source;
  }

  const Geometry& g = scene.intensity.geometry();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  if (*std::max_element(g.size.begin(), g.size.end()) > max_size)
    throw runtime_error("OpenGL", fmt::format("the volume ({}) exceeds the driver's 3-D texture size of {} voxels per axis; "
                                              "use --backend cpu", g.describe(), max_size));
  if (s.intensity_volume.data() != scene.intensity.data() || s.intensity_volume.geometry().size != g.size) {
    s.release_intensity();
    s.intensity = texture_3d(GL_R32F, GL_FLOAT, scene.intensity.data(), g, true);
    s.intensity_volume = scene.intensity;
  }
  s.textures.push_back(s.intensity);
  for (const auto& v : scene.strategy->volumes())
    s.textures.push_back(texture_3d(GL_R8, GL_UNSIGNED_BYTE, v.voxels.data(), g, v.linear));
  glCreateTextures(GL_TEXTURE_1D, 1, &s.tf);
  glTextureStorage1D(s.tf, 1, GL_RGBA32F, GLsizei(s.table.entries.size()));
  glTextureSubImage1D(s.tf, 0, 0, GLsizei(s.table.entries.size()), GL_RGBA, GL_FLOAT, s.table.entries.data());
  glTextureParameteri(s.tf, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(s.tf, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(s.tf, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  s.loaded = true;
}

Image GlRayCaster::render(const ViewSettings& view) {
  State& s = *state_;
  if (!s.loaded) throw runtime_error("render", "no scene loaded");
  s.context.make_current();
  const Geometry& g = s.scene.intensity.geometry();
  const MarchParameters m = march_parameters(g, view);
  const RayFrame f = ray_frame(view.camera, g, view.width, view.height);

  GLuint fbo, color;
  glCreateRenderbuffers(1, &color);
  glNamedRenderbufferStorage(color, GL_RGBA8, view.width, view.height);
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw runtime_error("OpenGL", fmt::format("could not create a {}x{} framebuffer", view.width, view.height));
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, view.width, view.height);
  glUseProgram(s.program);

  glUniform1i(s.at("u_intensity"), 0);
  glBindTextureUnit(0, s.textures[0]);
  glUniform1i(s.at("u_tf"), 1);
  glBindTextureUnit(1, s.tf);
  auto volumes = s.scene.strategy->volumes();
  for (size_t i = 0; i < volumes.size(); ++i) {
    glUniform1i(s.at(volumes[i].sampler.c_str()), GLint(2 + i));
    glBindTextureUnit(GLuint(2 + i), s.textures[1 + i]);
  }
  for (const auto& u : s.scene.strategy->uniforms()) {
    GLint loc = s.at(u.name.c_str());
    const float* v = u.value.data();
    switch (u.value.size()) {
      case 1: glUniform1fv(loc, 1, v); break;
      case 2: glUniform2fv(loc, 1, v); break;
      case 3: glUniform3fv(loc, 1, v); break;
      default: glUniform4fv(loc, 1, v); break;
    }
  }
  glUniform2f(s.at("u_tf_range"), float(s.table.lo), float(s.table.hi));
  glUniform1f(s.at("u_tf_size"), float(s.table.entries.size()));
  glUniform3fv(s.at("u_eye"), 1, f.eye.data());
  glUniform3fv(s.at("u_forward"), 1, f.forward.data());
  glUniform3fv(s.at("u_right"), 1, f.right.data());
  glUniform3fv(s.at("u_up"), 1, f.up.data());
  glUniform1f(s.at("u_half_height"), f.half_height);
  glUniform1f(s.at("u_aspect"), f.aspect);
  glUniform1i(s.at("u_perspective"), f.perspective);
  glUniform2f(s.at("u_resolution"), float(view.width), float(view.height));
  glUniform3fv(s.at("u_extent"), 1, m.extent.data());
  glUniform3fv(s.at("u_box_lo"), 1, m.box_lo.data());
  glUniform3fv(s.at("u_box_hi"), 1, m.box_hi.data());
  glUniform3f(s.at("u_size"), float(g.size[0]), float(g.size[1]), float(g.size[2]));
  glUniform3f(s.at("u_spacing"), float(g.spacing[0]), float(g.spacing[1]), float(g.spacing[2]));
  glUniform1f(s.at("u_step"), m.step_mm);
  glUniform1f(s.at("u_alpha_exponent"), m.alpha_exponent);
  glUniform1f(s.at("u_termination"), view.termination);
  glUniform1i(s.at("u_shading"), view.shading.enabled);
  glUniform4f(s.at("u_phong"), view.shading.ambient, view.shading.diffuse, view.shading.specular, view.shading.shininess);
  glUniform3f(s.at("u_background"), view.background.r, view.background.g, view.background.b);

  glBindVertexArray(s.vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<uint8_t> rgba(size_t(view.width) * view.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, view.width, view.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &color);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) throw runtime_error("OpenGL", fmt::format("rendering failed (GL error 0x{:x})", e));

  Image image(view.width, view.height);
  for (int y = 0; y < view.height; ++y) {
    const uint8_t* row = rgba.data() + size_t(view.height - 1 - y) * view.width * 4;
    for (int x = 0; x < view.width; ++x) std::memcpy(image.pixel(x, y), row + 4 * x, 3);
  }
  return image;
}

std::string GlRayCaster::describe() const { return state_->context.renderer(); }

}  // namespace stenomap::render
