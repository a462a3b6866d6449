#include "web/web_page.h"

#include <cstdlib>

#include <emscripten.h>

namespace crawlerlab::web {

namespace {

// The JavaScript halves live in page.js (Module.crawlerlab); these only cross the boundary.
EM_JS(char*, js_location_search, (), { return stringToNewUTF8(window.location.search); });
EM_JS(int, js_inner_width, (), { return window.innerWidth | 0; });
EM_JS(int, js_inner_height, (), { return window.innerHeight | 0; });
EM_JS(void, js_set_status, (const char* text), { Module.crawlerlab.setStatus(UTF8ToString(text)); });
EM_JS(void, js_download, (const char* path), { Module.crawlerlab.download(UTF8ToString(path)); });
EM_JS(void, js_open_picker, (), { Module.crawlerlab.openPicker(); });

}  // namespace

std::string location_search() {
  char* s = js_location_search();
  std::string out = s ? s : "";
  std::free(s);
  return out;
}

std::pair<int, int> window_inner_size() { return {js_inner_width(), js_inner_height()}; }

void set_status_text(const std::string& text) { js_set_status(text.c_str()); }

void offer_download(const std::string& path) { js_download(path.c_str()); }

void open_file_picker() { js_open_picker(); }

}  // namespace crawlerlab::web
