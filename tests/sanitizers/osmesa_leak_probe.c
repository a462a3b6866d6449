/* Shows that the ~480 bytes LeakSanitizer reports in OSMesaMakeCurrent are Mesa's own: this
 * program only creates, makes current and destroys one OSMesa context, as render/gl_context.cpp
 * does, and LSan reports the same leak. Not built by CMake; run it by hand:
 *   gcc -fsanitize=address -g tests/sanitizers/osmesa_leak_probe.c $(pkg-config --cflags --libs osmesa) -o /tmp/probe
 *   /tmp/probe    exits 1: "480 byte(s) leaked in 5 allocation(s)", from libOSMesa and
 *                 OSMesaMakeCurrent; LSAN_OPTIONS=suppressions=tests/sanitizers/lsan.supp: exits 0 */
#include <GL/osmesa.h>
#include <stddef.h>

int main(void) {
  static unsigned char pixels[16 * 16 * 4];
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
  if (!ctx) return 2;
  if (!OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) return 3;
  OSMesaDestroyContext(ctx);
  return 0;
}
