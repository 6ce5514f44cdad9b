#include "html.hpp"

#include <fmt/format.h>

#include "mapsim/report/svg.hpp"

namespace mapsim::report {

namespace {

constexpr const char* kStyle =
    R"(body { font-family: sans-serif; margin: 2em; max-width: 1400px; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
p.caption { color: #555; font-size: 0.9em; margin: 0.2em 0; }
p.note { color: #8a5a00; background: #fff6e0; padding: 0.3em 0.6em; }
figure { display: inline-block; margin: 0.5em 1em 1em 0; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { color: #555; font-size: 0.85em; })";

// Counts the images that loaded once everything has (or has failed to).
constexpr const char* kScript = R"(<script>
window.addEventListener('load', function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; ++i)
    if (images[i].complete && images[i].naturalWidth > 0) ++loaded;
  document.body.setAttribute('data-images', String(images.length));
  document.body.setAttribute('data-loaded', String(loaded));
});
</script>)";

}  // namespace

std::string html_page(const std::string& title, const std::string& body, int images) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<style>\n{1}\n</style>\n</head>\n<body data-images=\"{2}\" data-loaded=\"0\">\n<h1>{0}</h1>\n{3}{4}\n"
      "</body>\n</html>\n",
      xml_escape(title), kStyle, images, body, kScript);
}

std::string html_figure(const std::string& src, const std::string& caption) {
  return fmt::format("<figure><img src=\"{0}\" alt=\"{1}\"><figcaption>{1}</figcaption></figure>\n",
                     xml_escape(src), xml_escape(caption));
}

std::string html_note(const std::string& text) { return "<p class=\"note\">" + xml_escape(text) + "</p>\n"; }

}  // namespace mapsim::report
