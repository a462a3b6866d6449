// What the C++ side of the page asks of the browser (implemented in web_page.cpp over page.js).
#pragma once

#include <string>
#include <utility>

namespace crawlerlab::web {

// The page's query string, e.g. "?policy=reference-hive&suckers=12".
std::string location_search();
// The browser window's inner size in CSS pixels (the canvas fills it).
std::pair<int, int> window_inner_size();
// Replaces the text of <pre id="status">.
void set_status_text(const std::string& text);
// Offers the file at `path` of the page's file system as a download, under its own name.
void offer_download(const std::string& path);
// Opens the file picker for a policy file; page.js hands the chosen file to the lab.
void open_file_picker();

}  // namespace crawlerlab::web
