// The one GL-context unit: an offscreen OpenGL context current on the
// calling thread, from OSMesa (default) or EGL surfaceless. No display is
// needed. The chosen library is loaded at run time (dlopen, RTLD_GLOBAL) and
// the other is never loaded: both export GL entry points, and MuJoCo's GL
// loader must see only the one whose context is current.
#ifndef PG_RENDER_GL_CONTEXT_H_
#define PG_RENDER_GL_CONTEXT_H_

#include <string>

namespace pg {

enum class GlBackend { kOsmesa, kEgl };

// "osmesa" / "egl"; throws pg::Error listing the valid names.
GlBackend ParseGlBackend(const std::string& name);
std::string GlBackendName(GlBackend backend);

class GlContext {
 public:
  // Creates the context and makes it current. Throws pg::Error with the
  // backend's own failure (library missing, no surfaceless platform, ...).
  // A process uses one backend: asking for the other later throws.
  explicit GlContext(GlBackend backend = GlBackend::kOsmesa);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  GlBackend backend() const { return backend_; }
  // GL_MAX_RENDERBUFFER_SIZE: the largest offscreen image side, px.
  int max_renderbuffer_size() const { return max_renderbuffer_; }
  // GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }

  void MakeCurrent();

 private:
  GlBackend backend_;
  void* handle_ = nullptr;           // OSMesaContext or EGLContext
  void* display_ = nullptr;          // EGLDisplay
  unsigned char* buffer_ = nullptr;  // OSMesa's tiny default framebuffer
  int max_renderbuffer_ = 0;
  std::string renderer_;
};

}  // namespace pg

#endif  // PG_RENDER_GL_CONTEXT_H_
