#include "bench/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

// Mesa 22's OSMesa keeps the framebuffer object it makes in OSMesaMakeCurrent in a
// process-wide table until exit (480 bytes per context, unbinding does not release it), which
// LeakSanitizer reports at exit and turns into a failing exit code. Suppress exactly those,
// in sanitizer builds only; LeakSanitizer looks this hook up by name.
#if defined(__SANITIZE_ADDRESS__)
#define EODBENCH_LSAN_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EODBENCH_LSAN_HOOK 1
#endif
#endif
#ifdef EODBENCH_LSAN_HOOK
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace eodbench {

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width),
      height_(height),
      buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
  // RGBA with 24-bit depth and 8-bit stencil, no accumulation buffer, no shared lists:
  // what MuJoCo's record.cc sample asks for.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: could not create a GL context");
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  // Unbinding first lets Mesa free the framebuffer it made for this context's buffer.
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(context_)) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::MakeCurrent() {
  // Rebinding revalidates Mesa's framebuffer; skip it when this context is already current.
  if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(context_)) return;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("OSMesa: could not make the " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " context current");
  }
}

}  // namespace eodbench
