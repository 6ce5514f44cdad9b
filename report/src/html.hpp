#pragma once
// index.html's pieces: the page around a body, a figure, a note.
#include <string>

namespace mapsim::report {

// A complete page. Its script, on window load, writes into <body> data-images (the <img> count) and
// data-loaded (how many of them loaded), for a headless browser to check.
std::string html_page(const std::string& title, const std::string& body, int images);
std::string html_figure(const std::string& src, const std::string& caption);
std::string html_note(const std::string& text);

}  // namespace mapsim::report
