#include "render/gl.h"

#include <cctype>

namespace crawlerlab::render {

std::string renderer_string() {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "unknown";
}

std::string sanitized_renderer(const std::string& renderer) {
  std::string out;
  for (char c : renderer) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') out += c;
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "unknown" : out;
}

}  // namespace crawlerlab::render
