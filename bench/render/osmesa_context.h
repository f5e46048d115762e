#ifndef EODBENCH_BENCH_RENDER_OSMESA_CONTEXT_H_
#define EODBENCH_BENCH_RENDER_OSMESA_CONTEXT_H_

#include <vector>

namespace eodbench {

// A headless OpenGL context (Mesa's software rasteriser: no display, no GPU) that owns its
// OSMesa handle and default framebuffer. MuJoCo draws into its own offscreen framebuffer
// object (mjFB_OFFSCREEN), so the default framebuffer here only has to exist.
//
// MuJoCo 2.2 resolves GL entry points at mjr_makeContext through its own loader, which finds
// OSMesaGetProcAddress in the process (this library links libOSMesa and nothing else of GL).
// One context may be current per thread; every GL call of a RenderContext must happen while
// its OsMesaContext is current (MakeCurrent).
class OsMesaContext {
 public:
  // @throws std::runtime_error if Mesa cannot create or bind the context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // binds this context to the calling thread; @throws std::runtime_error on failure.
  void MakeCurrent();

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so callers need no GL headers
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;  // RGBA default framebuffer
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_OSMESA_CONTEXT_H_
