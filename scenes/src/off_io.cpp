#include "mapsim/scenes/off_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "mapsim/common/error.hpp"
#include "mapsim/common/io.hpp"

namespace mapsim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLayout = "expected ModelNet's layout <class>/<train|test>/<name>.off";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n\f\v") - first + 1);
}

std::vector<std::string_view> split_tokens(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    const size_t start = s.find_first_not_of(" \t\r\f\v", i);
    if (start == std::string_view::npos) break;
    const size_t end = std::min(s.find_first_of(" \t\r\f\v", start), s.size());
    out.push_back(s.substr(start, end - start));
    i = end;
  }
  return out;
}

// The meaningful lines of an OFF text: comments cut, blank lines skipped, numbered from 1.
class OffLines {
 public:
  OffLines(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  // The next non-blank line, or false at the end of the text.
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      const size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view raw = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      raw = trim(raw.substr(0, raw.find('#')));
      if (!raw.empty()) {
        line = raw;
        return true;
      }
    }
    return false;
  }

  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) const {
    throw_error("{}:{}: {}", source_, number_, fmt::format(format, std::forward<Args>(args)...));
  }

  long long integer(std::string_view token, const char* what) const {
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
      fail("bad {} '{}': not an integer", what, token);
    return value;
  }

  float coordinate(std::string_view token) const {
    if (token.starts_with('+')) token.remove_prefix(1);
    float value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
      fail("bad coordinate '{}': not a number", token);
    if (!std::isfinite(value)) fail("coordinate '{}' is not finite", token);
    return value;
  }

 private:
  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
  int number_ = 0;
};

}  // namespace

std::string format_off(std::span<const Vec3f> positions, std::span<const Vec3u> triangles) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "OFF\n{} {} 0\n", positions.size(), triangles.size());
  // fmt prints the shortest text that reads back to the same float.
  for (const Vec3f& p : positions) fmt::format_to(std::back_inserter(out), "{} {} {}\n", p.x(), p.y(), p.z());
  for (const Vec3u& t : triangles) fmt::format_to(std::back_inserter(out), "3 {} {} {}\n", t[0], t[1], t[2]);
  return fmt::to_string(out);
}

void write_off(const fs::path& path, std::span<const Vec3f> positions, std::span<const Vec3u> triangles) {
  write_text_atomic(path, format_off(positions, triangles));
}

OffMesh read_off(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw_error("{}: no such file", path.string());
  if (!fs::is_regular_file(path, ec)) throw_error("{}: not a regular file", path.string());
  return parse_off(read_text(path), path.string());
}

OffMesh parse_off(std::string_view text, const std::string& source) {
  OffLines lines(text, source);
  std::string_view line;
  if (!lines.next(line)) throw_error("{}: empty file (expected an OFF header)", source);

  // Header: [C][N]OFF, with the counts on the next line or, as in many ModelNet files, glued to it.
  const size_t keyword_end = std::min(line.find_first_not_of("CNOF"), line.size());
  const std::string_view keyword = line.substr(0, keyword_end);
  if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF")
    lines.fail("expected an OFF header, got '{}'", line.substr(0, 40));
  std::string_view counts_line = trim(line.substr(keyword_end));
  if (counts_line.empty() && !lines.next(counts_line))
    throw_error("{}: truncated after the header (expected '<vertices> <faces> <edges>')", source);
  const auto counts = split_tokens(counts_line);
  if (counts.size() < 2 || counts.size() > 3)
    lines.fail("bad counts '{}': expected '<vertices> <faces> <edges>'", counts_line);
  const long long nv = lines.integer(counts[0], "vertex count"), nf = lines.integer(counts[1], "face count");
  if (nv < 0 || nf < 0 || nv > UINT32_MAX) lines.fail("bad counts '{}': out of range", counts_line);

  OffMesh mesh;
  // A vertex line takes at least 6 bytes, so a huge count in a small file cannot make us allocate.
  mesh.positions.reserve(
      static_cast<size_t>(std::min<long long>(nv, static_cast<long long>(text.size() / 6))));
  for (long long i = 0; i < nv; ++i) {
    if (!lines.next(line))
      throw_error("{}: truncated: {} of {} vertices, then the end of the file", source, i, nv);
    const auto t = split_tokens(line);
    if (t.size() < 3) lines.fail("vertex {}: expected 3 coordinates, got {}", i, t.size());
    mesh.positions.emplace_back(lines.coordinate(t[0]), lines.coordinate(t[1]), lines.coordinate(t[2]));
  }
  mesh.triangles.reserve(
      static_cast<size_t>(std::min<long long>(nf, static_cast<long long>(text.size() / 8))));
  std::vector<uint32_t> face;
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next(line))
      throw_error("{}: truncated: {} of {} faces, then the end of the file", source, f, nf);
    const auto t = split_tokens(line);
    const long long n = lines.integer(t[0], "face size");
    if (n < 3) lines.fail("face {}: a face needs at least 3 vertices, got {}", f, n);
    if (static_cast<long long>(t.size()) < n + 1)
      lines.fail("face {}: lists {} vertices but gives {}", f, n, t.size() - 1);
    face.clear();
    for (long long k = 1; k <= n; ++k) {
      const long long index = lines.integer(t[static_cast<size_t>(k)], "vertex index");
      if (index < 0 || index >= nv)
        lines.fail("face {}: vertex index {} out of range (0..{})", f, index, nv - 1);
      face.push_back(static_cast<uint32_t>(index));
    }
    for (size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.emplace_back(face[0], face[k], face[k + 1]);
  }
  return mesh;
}

std::vector<ModelNetEntry> scan_modelnet_folder(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw_error("{}: not a folder ({})", root.string(), kLayout);
  // Sorted listing of one folder; hidden entries skipped.
  const auto list = [](const fs::path& dir) {
    std::vector<fs::directory_entry> out;
    std::error_code list_ec;
    for (fs::directory_iterator it(dir, list_ec), end; !list_ec && it != end; it.increment(list_ec))
      if (!it->path().filename().string().starts_with('.')) out.push_back(*it);
    if (list_ec) throw_error("{}: cannot list folder: {}", dir.string(), list_ec.message());
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
    return out;
  };
  std::vector<ModelNetEntry> entries;
  int classes = 0;
  for (const auto& class_dir : list(root)) {
    if (!class_dir.is_directory(ec)) continue;
    ++classes;
    bool has_split = false;
    for (const char* split : {"train", "test"}) {
      const fs::path dir = class_dir.path() / split;
      if (!fs::is_directory(dir, ec)) continue;
      has_split = true;
      for (const auto& file : list(dir)) {
        if (lower_extension(file.path()) == ".off" && file.is_regular_file(ec))
          entries.push_back({class_dir.path().filename().string(), split, file.path()});
      }
    }
    if (!has_split)
      throw_error("{}: class folder has neither train/ nor test/ ({})", class_dir.path().string(), kLayout);
  }
  if (classes == 0) throw_error("{}: no class folders ({})", root.string(), kLayout);
  if (entries.empty())
    throw_error("{}: no .off files under <class>/<train|test>/ ({})", root.string(), kLayout);
  return entries;
}

}  // namespace mapsim
