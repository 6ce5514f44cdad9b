#include "mapsim/common/io.hpp"

#include <fmt/format.h>
#include <linux/magic.h>
#include <spng.h>
#include <sys/statfs.h>
#include <sys/statvfs.h>
#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "deflate.hpp"

namespace mapsim {

namespace {

std::string errno_text() { return std::strerror(errno); }

// The pid keeps temporaries of concurrent writers (MPI ranks, shards) apart.
fs::path temporary_name(const fs::path& path) {
  return path.parent_path() / fmt::format(".{}.{}.tmp", path.filename().string(), ::getpid());
}

// The PNG at `path`, which must have `channels` samples of `bit_depth` bits a pixel.
DecodedPng read_png(const fs::path& path, int channels, int bit_depth, const char* what) {
  if (!fs::exists(path)) throw_error("{}: no such file", path.string());
  DecodedPng png = decode_png(read_file(path), path.string());
  if (png.channels != channels || png.bit_depth != bit_depth)
    throw_error("{}: expected a {} PNG, found {} channel(s) of depth {}", path.string(), what, png.channels,
                png.bit_depth);
  return png;
}

template <typename T>
Image<T> to_image(const DecodedPng& png) {
  MAPSIM_CHECK_EQ(png.pixels.size(), sizeof(T) * static_cast<size_t>(png.width) * png.height);
  Image<T> image(png.width, png.height);
  std::memcpy(image.data(), png.pixels.data(), png.pixels.size());
  return image;
}

}  // namespace

void write_file_atomic(const fs::path& path, std::span<const uint8_t> bytes) {
  const fs::path tmp = temporary_name(path);
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw_error("{}: cannot create file: {}", path.string(), errno_text());
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool flushed = std::fflush(file) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    std::remove(tmp.c_str());
    errno = saved_errno;
    throw_error("{}: write failed: {}", path.string(), errno_text());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw_error("{}: cannot rename into place: {}", path.string(), ec.message());
  }
}

void write_text_atomic(const fs::path& path, const std::string& text) {
  write_file_atomic(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::vector<uint8_t> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_error("{}: cannot open for reading", path.string());
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw_error("{}: read failed", path.string());
  return bytes;
}

std::string read_text(const fs::path& path) {
  const auto bytes = read_file(path);
  return std::string(bytes.begin(), bytes.end());
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void ensure_writable_dir(const fs::path& dir) {
  if (dir.empty()) throw_error("output folder: empty path");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw_error("{}: exists and is not a folder", dir.string());
  fs::create_directories(dir, ec);
  if (ec) throw_error("{}: cannot create folder: {}", dir.string(), ec.message());
  const fs::path probe = dir / fmt::format(".mapsim-write-probe.{}", ::getpid());
  std::FILE* file = std::fopen(probe.c_str(), "wb");
  if (!file) throw_error("{}: folder is not writable: {}", dir.string(), errno_text());
  std::fclose(file);
  std::remove(probe.c_str());
}

void check_can_create_dir(const fs::path& dir) {
  if (dir.empty()) throw_error("output folder: empty path");
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw_error("{}: cannot be created as a folder ({} is not a folder)", dir.string(), existing.string());
  // access() answers yes to root everywhere; /proc, /sys and read-only mounts still refuse new files.
  struct statfs fs_info {};
  struct statvfs vfs_info {};
  const bool pseudo = ::statfs(existing.c_str(), &fs_info) == 0 &&
                      (fs_info.f_type == PROC_SUPER_MAGIC || fs_info.f_type == SYSFS_MAGIC);
  const bool read_only = ::statvfs(existing.c_str(), &vfs_info) == 0 && (vfs_info.f_flag & ST_RDONLY);
  if (::access(existing.c_str(), W_OK | X_OK) != 0 || pseudo || read_only)
    throw_error("{}: folder is not writable ({})", dir.string(), existing.string());
}

namespace {

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

void put_chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t size) {
  put_u32(out, static_cast<uint32_t>(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<uint32_t>(crc32(0, out.data() + start, static_cast<uInt>(size + 4))));
}

}  // namespace

std::vector<uint8_t> encode_png(const uint8_t* pixels, int width, int height, PngFormat format) {
  const int channels = format == PngFormat::kGrey8 || format == PngFormat::kGrey16 ? 1
                       : format == PngFormat::kRgb8                                ? 3
                                                                                   : 4;
  const int sample_bytes = format == PngFormat::kGrey16 ? 2 : 1;
  const size_t row_bytes = static_cast<size_t>(width) * channels * sample_bytes;
  // Every row with the "Up" filter (difference to the row above) and big-endian 16-bit samples. One
  // fixed filter and a deflate of runs only: libpng's adaptive filter search was half of a dataset's
  // write time, libdeflate's fastest level 0.83x a render (docs/results/notes/2026-12-22-png-runs.md).
  thread_local std::vector<uint8_t> filtered;  // kept: a fresh one faults in every page
  filtered.resize((row_bytes + 1) * static_cast<size_t>(height));
  std::vector<uint8_t> previous(row_bytes, 0), current(row_bytes);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = pixels + static_cast<size_t>(y) * row_bytes;
    if (sample_bytes == 2)
      for (size_t i = 0; i < row_bytes; i += 2) current[i] = row[i + 1], current[i + 1] = row[i];
    else
      std::memcpy(current.data(), row, row_bytes);
    uint8_t* out = filtered.data() + static_cast<size_t>(y) * (row_bytes + 1);
    out[0] = 2;
    for (size_t i = 0; i < row_bytes; ++i) out[i + 1] = static_cast<uint8_t>(current[i] - previous[i]);
    std::swap(previous, current);
  }
  const std::vector<uint8_t> compressed =
      zlib_compress_runs(filtered, static_cast<size_t>(channels) * sample_bytes);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> header;
  put_u32(header, static_cast<uint32_t>(width));
  put_u32(header, static_cast<uint32_t>(height));
  const uint8_t colour_type = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  header.insert(header.end(), {static_cast<uint8_t>(8 * sample_bytes), colour_type, 0, 0, 0});
  put_chunk(png, "IHDR", header.data(), header.size());
  put_chunk(png, "IDAT", compressed.data(), compressed.size());
  put_chunk(png, "IEND", nullptr, 0);
  return png;
}

std::vector<uint8_t> encode_png(const Image<Rgb8>& image) {
  return encode_png(image.data()->data(), image.width(), image.height(), PngFormat::kRgb8);
}
std::vector<uint8_t> encode_png(const Image<uint8_t>& image) {
  return encode_png(image.data(), image.width(), image.height(), PngFormat::kGrey8);
}
std::vector<uint8_t> encode_png(const Image<uint16_t>& image) {
  return encode_png(reinterpret_cast<const uint8_t*>(image.data()), image.width(), image.height(),
                    PngFormat::kGrey16);
}

namespace {

// The output layout that keeps every sample of a PNG of this colour type and depth: 16-bit samples stay
// 16-bit (host order), palettes become RGB, grey below 8 bits becomes 8-bit grey.
std::pair<spng_format, int> png_layout(const spng_ihdr& ihdr) {
  const bool wide = ihdr.bit_depth == 16;
  switch (ihdr.color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      return {wide ? SPNG_FMT_PNG : SPNG_FMT_G8, 1};
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      return {wide ? SPNG_FMT_GA16 : SPNG_FMT_GA8, 2};
    case SPNG_COLOR_TYPE_TRUECOLOR:
      return {wide ? SPNG_FMT_PNG : SPNG_FMT_RGB8, 3};
    case SPNG_COLOR_TYPE_INDEXED:
      return {SPNG_FMT_RGB8, 3};
    default:
      return {wide ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8, 4};
  }
}

}  // namespace

DecodedPng decode_png(std::span<const uint8_t> bytes, const std::string& what) {
  const std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
  MAPSIM_CHECK(ctx != nullptr);
  const auto fail = [&](int error) {
    throw_error("{}: not a readable PNG image ({})", what, spng_strerror(error));
  };
  if (const int e = spng_set_image_limits(ctx.get(), kMaxImageSide, kMaxImageSide)) fail(e);
  if (const int e = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size())) fail(e);
  spng_ihdr ihdr{};
  if (const int e = spng_get_ihdr(ctx.get(), &ihdr)) fail(e);
  const auto [format, channels] = png_layout(ihdr);
  size_t size = 0;
  if (const int e = spng_decoded_image_size(ctx.get(), format, &size)) fail(e);
  if (size > kMaxImageBytes)
    throw_error("{}: a {}x{} PNG decodes to {} bytes, more than the {} an image may have", what, ihdr.width,
                ihdr.height, size, kMaxImageBytes);
  DecodedPng png{static_cast<int>(ihdr.width), static_cast<int>(ihdr.height), channels,
                 ihdr.bit_depth == 16 ? 16 : 8, std::vector<uint8_t>(size)};
  if (const int e = spng_decode_image(ctx.get(), png.pixels.data(), size, format, 0)) fail(e);
  return png;
}

Image<Rgb8> read_png_rgb(const fs::path& path) { return to_image<Rgb8>(read_png(path, 3, 8, "8-bit RGB")); }
Image<uint8_t> read_png_u8(const fs::path& path) {
  return to_image<uint8_t>(read_png(path, 1, 8, "8-bit grey"));
}
Image<uint16_t> read_png_u16(const fs::path& path) {
  return to_image<uint16_t>(read_png(path, 1, 16, "16-bit grey"));
}

void check_image_sides(int64_t width, int64_t height, std::string_view kind, const std::string& what) {
  if (width <= 0 || height <= 0) throw_error("{}: a {}x{} {} has no pixels", what, width, height, kind);
  if (width > kMaxImageSide || height > kMaxImageSide)
    throw_error("{}: a {}x{} {} is larger than {} pixels a side", what, width, height, kind, kMaxImageSide);
}

std::vector<uint8_t> encode_npy(const float* data, std::span<const size_t> shape) {
  std::string shape_text;
  size_t count = 1;
  for (size_t extent : shape) {
    shape_text += fmt::format("{}, ", extent);
    count *= extent;
  }
  if (shape.size() > 1) shape_text.resize(shape_text.size() - 2);
  std::string header = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}), }}", shape_text);
  // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64.
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::vector<uint8_t> bytes = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
  bytes.push_back(static_cast<uint8_t>(header.size() & 0xff));
  bytes.push_back(static_cast<uint8_t>(header.size() >> 8));
  bytes.insert(bytes.end(), header.begin(), header.end());
  const auto* raw = reinterpret_cast<const uint8_t*>(data);
  bytes.insert(bytes.end(), raw, raw + count * sizeof(float));
  return bytes;
}

std::vector<uint8_t> encode_npy(const Image<float>& image) {
  const size_t shape[] = {static_cast<size_t>(image.height()), static_cast<size_t>(image.width())};
  return encode_npy(image.data(), shape);
}

Image<float> read_npy_f32(const fs::path& path) {
  const auto bytes = read_file(path);
  const auto fail = [&](const char* why) -> Image<float> {
    throw_error("{}: not a float32 .npy image: {}", path.string(), why);
  };
  if (bytes.size() < 10 || bytes[0] != 0x93 || std::memcmp(&bytes[1], "NUMPY", 5) != 0)
    return fail("bad magic");
  if (bytes[6] != 1) return fail("only format version 1.0 is read");
  const size_t header_len = bytes[8] | (static_cast<size_t>(bytes[9]) << 8);
  if (10 + header_len > bytes.size()) return fail("truncated header");
  const std::string header(bytes.begin() + 10, bytes.begin() + 10 + static_cast<long>(header_len));
  if (header.find("'descr': '<f4'") == std::string::npos) return fail("dtype is not '<f4'");
  if (header.find("'fortran_order': False") == std::string::npos) return fail("Fortran order");
  const size_t open = header.find("'shape': (");
  if (open == std::string::npos) return fail("no shape");
  int height = 0, width = 0;
  if (std::sscanf(header.c_str() + open + 10, "%d, %d)", &height, &width) != 2 || height < 0 || width < 0)
    return fail("shape is not (H, W)");
  const size_t payload = static_cast<size_t>(height) * static_cast<size_t>(width) * sizeof(float);
  if (bytes.size() != 10 + header_len + payload) return fail("payload size does not match the shape");
  Image<float> image(width, height);
  std::memcpy(image.data(), bytes.data() + 10 + header_len, payload);
  return image;
}

}  // namespace mapsim
